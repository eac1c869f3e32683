"""shadelab.batch(): many images in one call, here or on a Dask cluster.

The jobs are those of ``shadelab batch``: a .jsonl or .toml file, or dicts with the keys of a
JSON job. Locally the C++ runner of ``shadelab batch`` renders them and writes DIR/report.jsonl;
with a ``distributed.Client`` the jobs are expanded here, grouped by the mesh they read into
chunks, each chunk rendered on a worker by the runner that worker process keeps (its meshes
stay loaded from one chunk to the next), and the report written here.
"""

from __future__ import annotations

import _thread
import os

from . import _shadelab
from ._options import Light

# `import shadelab` imports this module, so what it imports at the top is paid by every script
# (json, fcntl are imported when a batch runs); no NumPy nor distributed: a local batch imports
# neither, and a client's module was imported by whoever made the client.

_DEFAULT_MESH_CACHE_MB = 1024
# Chunks per Dask worker: enough that a slow chunk does not leave the others idle, few enough
# that each chunk holds many jobs of one mesh.
_CHUNKS_PER_WORKER = 4


def _usage(message: str) -> Exception:
    return _shadelab.UsageError(message)


def _path(name: str, value) -> str:
    if not isinstance(value, (str, os.PathLike)):
        raise _usage(f"{name}: expected a str path, got {value!r}")
    path = os.fspath(value)
    if not isinstance(path, str):
        raise _usage(f"{name}: expected a str path, got {value!r}")
    if "\0" in path:
        raise _usage(f"{name}: contains a NUL character, got {path!r}")
    return path


def _natural(where: str, value):
    """value as JSON's types: what a JSON job would hold for it (None: leave the key out)."""
    if value is None or isinstance(value, (str, bool, int, float)):
        return value
    if isinstance(value, os.PathLike):
        return _path(where, value)
    if isinstance(value, Light):
        return {key: _natural(f"{where} {key}", item) for key, item in value.keys.items()}
    if isinstance(value, dict):
        return {key: _natural(f"{where} {key}", item) for key, item in value.items()}
    if type(value).__name__ == "bool_":
        return bool(value)
    if isinstance(value, (_shadelab.Mesh, _shadelab.Scene)):
        raise _usage(f"{where}: a batch job names its mesh or scene by a path or a primitive spec "
                     f"(a {type(value).__name__} in memory cannot be sent to the runner; save it "
                     "first)")
    tolist = getattr(value, "tolist", None)  # a NumPy array or scalar
    if tolist is not None:
        return _natural(where, tolist())
    if isinstance(value, (list, tuple)):
        return [_natural(where, item) for item in value]
    import numbers  # only here: a number type other than int and float

    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    raise _usage(f"{where}: expected a str, number, bool, path, Light or a sequence of them, got "
                 f"{value!r}")


def _job_text(position: int, job) -> str:
    import json

    where = f"jobs[{position}]"
    if not isinstance(job, dict):
        raise _usage(f"{where}: expected a dict of a job's options, got {job!r}")
    fields = {}
    for key, value in job.items():
        if not isinstance(key, str):
            raise _usage(f"{where}: expected option names as str keys, got {key!r}")
        value = _natural(f"{where} {key}", value)
        if value is not None:  # as render(): None is the default, as if not given
            fields[key] = value
    return json.dumps(fields, ensure_ascii=False)


def _source(jobs):
    """The C++ job list of jobs (a path, or an iterable of dicts)."""
    if isinstance(jobs, (str, os.PathLike)):
        path = _path("jobs", jobs)
        # Absolute, so that the jobs' resolved paths name the same files from a worker's folder.
        return _shadelab._open_jobs(path if path == "-" else os.path.abspath(path))
    if isinstance(jobs, dict):
        raise _usage("jobs: expected a path or an iterable of dicts, got a dict (one job: [job])")
    try:
        items = iter(jobs)
    except TypeError:
        raise _usage(f"jobs: expected a path or an iterable of dicts, got {jobs!r}") from None
    texts = [_job_text(position, job) for position, job in enumerate(items)]
    return _shadelab._dict_jobs(texts, os.getcwd())


def _shard(shard) -> tuple[int, int]:
    if shard is None:
        return 0, 1
    text = shard if isinstance(shard, str) else None
    try:
        if text is not None:
            index, count = (int(part) for part in text.split("/"))
        else:
            index, count = shard
            if isinstance(index, bool) or isinstance(count, bool):
                raise TypeError
            index, count = int(index), int(count)
    except (TypeError, ValueError):
        raise _usage(f"shard: expected (I, N) or 'I/N', got {shard!r}") from None
    if not 0 <= index < count:
        raise _usage(f"shard: expected 0 <= I < N, got {index}/{count}")
    return index, count


def _whole(name: str, value, default: int, minimum: int) -> int:
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise _usage(f"{name}: expected a whole number >= {minimum}, got {value!r}")
    return value


def _cache_bytes(mesh_cache_mb) -> int:
    if mesh_cache_mb is None:
        mesh_cache_mb = _DEFAULT_MESH_CACHE_MB
    if isinstance(mesh_cache_mb, bool) or not isinstance(mesh_cache_mb, (int, float)) or not (
        0 <= mesh_cache_mb < 2**40
    ):
        raise _usage(f"mesh_cache_mb: expected a number of megabytes >= 0, got {mesh_cache_mb!r}")
    return int(mesh_cache_mb * 2**20)


def _report_path(out_dir: str) -> str:
    return os.path.join(out_dir, "report.jsonl")


def _read_report(out_dir: str) -> dict[int, str]:
    """The last line of each job in DIR/report.jsonl (none when there is no report)."""
    import json

    lines: dict[int, str] = {}
    try:
        with open(_report_path(out_dir), encoding="utf-8") as report:
            for line in report:
                # Only whole lines: another shard may be writing the last one.
                if not line.endswith("\n"):
                    break
                try:
                    lines[json.loads(line)["job"]] = line.rstrip("\n")
                except (ValueError, KeyError, TypeError):
                    continue
    except FileNotFoundError:
        pass
    return lines


def _reports(lines: dict[int, str], indices) -> list[dict]:
    import json

    return [json.loads(lines[i]) for i in indices]


# --- Dask -------------------------------------------------------------------------------------

# The runner of this process when it is a Dask worker: kept from one chunk to the next so that
# its meshes stay loaded. A chunk with other options (another folder) replaces it.
_WORKER_RUNNER = None
_WORKER_LOCK = _thread.allocate_lock()
# Meshes this process's runners loaded, over all of them (what the tests check the cache by).
_WORKER_LOADS = 0


def _worker_threads() -> int:
    try:
        from distributed import get_worker

        return max(1, int(get_worker().state.nthreads))
    except (ImportError, ValueError, AttributeError):
        return 1


def _run_chunk(jobs, options):
    """Renders a chunk of jobs on a Dask worker; returns their report lines."""
    global _WORKER_RUNNER, _WORKER_LOADS
    out_dir, force, workers, cache_bytes, stats = options
    # A worker's threads each take a chunk; they share its runner (and meshes) one at a time,
    # and the runner spreads a chunk over as many threads as the worker has.
    with _WORKER_LOCK:
        if _WORKER_RUNNER is None or _WORKER_RUNNER[0] != options:
            threads = workers or _worker_threads()
            _WORKER_RUNNER = None  # the old runner's meshes go before the new one loads any
            runner = _shadelab._BatchRunner(out_dir, force, threads, 0, 1, cache_bytes, stats)
            _WORKER_RUNNER = (options, runner)
        runner = _WORKER_RUNNER[1]
        before = runner.mesh_loads()
        lines = runner.run_jobs(jobs)
        _WORKER_LOADS += runner.mesh_loads() - before
        return lines


def _worker_loads() -> int:
    """Meshes this process's runners have loaded (client.run(_worker_loads) asks each worker)."""
    return _WORKER_LOADS


def _chunks(jobs: list, count: int) -> list[list]:
    """jobs in at most about count chunks, each holding whole runs of one group (one mesh or
    scene), groups in the order they first appear: a worker loads a mesh once for a run of jobs
    rather than once per job."""
    groups: dict[str, list] = {}
    for job in jobs:
        groups.setdefault(job.group_key, []).append(job)
    size = max(1, -(-len(jobs) // max(1, count)))
    chunks, current = [], []
    for group in groups.values():
        for job in group:
            current.append(job)
            if len(current) == size:
                chunks.append(current)
                current = []
    if current:
        chunks.append(current)
    return chunks


class _FolderLock:
    """flock on DIR, as `shadelab batch` takes it: exclusive for a whole batch, shared for a
    shard, so that a whole batch never shares DIR with another run."""

    def __init__(self, out_dir: str, exclusive: bool) -> None:
        import fcntl

        try:
            os.makedirs(out_dir, exist_ok=True)
            self._fd = os.open(out_dir, os.O_RDONLY | os.O_DIRECTORY)
        except OSError as e:
            raise _shadelab.OutputError(f"{out_dir}: cannot make the batch folder: "
                                        f"{e.strerror}") from None
        try:
            fcntl.flock(self._fd, (fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH) | fcntl.LOCK_NB)
        except OSError:
            os.close(self._fd)
            raise _usage(f"{out_dir}: another shadelab batch is running in this folder" + (
                " (only sharded runs, shard=(I, N), can share a folder)" if exclusive
                else " without shard=")) from None

    def close(self) -> None:
        os.close(self._fd)


def _write_report(out_dir: str, lines: dict[int, str], sharded: bool, ours: list[int]) -> None:
    path = _report_path(out_dir)
    if sharded:
        # As a shard of `shadelab batch`: appended, one write of a whole line each, since other
        # shards may be appending too.
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            for i in ours:
                os.write(fd, (lines[i] + "\n").encode("utf-8"))
        finally:
            os.close(fd)
        return
    _shadelab._write_report(path, "".join(lines[i] + "\n" for i in sorted(lines)))


def _run_on(client, source, out_dir, force, shard, workers, cache_bytes, stats) -> list[dict]:
    import json

    index, count = shard
    if source.has_sheet():
        raise _usage(
            "jobs: a sweep with a [sheet] is composed in one process from its panels: run it "
            "without client= (shadelab.batch or shadelab batch), or without its [sheet] table "
            "to render the panels on the cluster")
    # Every job of the list, duplicate outputs marked as the runner marks them over a whole
    # list (a worker sees only its chunk), then this shard's.
    jobs = [job for job in source.jobs() if job.index % count == index]
    ours = [job.index for job in jobs]
    folder = _FolderLock(out_dir, exclusive=count == 1)
    try:
        processes = max(1, len(client.scheduler_info()["workers"]))
        chunks = _chunks(jobs, processes * _CHUNKS_PER_WORKER)
        options = (out_dir, bool(force), workers, cache_bytes, bool(stats))
        futures = client.map(_run_chunk, chunks, options=options, pure=False)
        done = {}
        for chunk in client.gather(futures):
            for line in chunk:
                done[json.loads(line)["job"]] = line
        # A whole batch's report is every job's last line, as `shadelab batch` rewrites it.
        if count > 1:
            lines = done
        else:
            earlier = _read_report(out_dir)
            lines = {i: line for i, line in earlier.items() if i < len(source)}
            lines.update(done)
        _write_report(out_dir, lines, count > 1, ours)
    finally:
        folder.close()
    return _reports(done, ours)


def batch(jobs, out_dir, /, *, client=None, force=False, shard=None, workers=None,
          mesh_cache_mb=None, stats=False) -> list[dict]:
    """Renders many jobs into out_dir, as ``shadelab batch JOBS -o DIR`` does.

    jobs: a .jsonl (JSON Lines) or .toml (sweep) file, or an iterable of dicts, each a JSON
    job's keys (option names, "mesh", "scene", "output", "light", "depth", ...) with Python
    values (str, numbers, bools, tuples, Light, NumPy arrays; None leaves the key out). Paths in
    a file are relative to its folder, in dicts to the current folder.

    Returns the report: one dict per job in job order, {"job", "output", "status" ("ok",
    "error" or "skipped"), "error" (None or the message), "ms"} and "stats" with stats=True,
    as the lines of out_dir/report.jsonl. A job that fails is an "error" entry and the others go
    on; an unreadable jobs file raises InputError, a bad argument UsageError, a folder that
    cannot be written OutputError.

    client: a distributed.Client: the jobs are grouped by the mesh or scene they read, sent to
    its workers in chunks (each worker process keeps its runner and meshes between chunks),
    and the report is written here. The workers must import shadelab and see the same paths.
    force: redo jobs whose outputs exist (else "skipped"). shard: (I, N) or "I/N", the jobs
    with index % N == I. workers: render threads (default: the cores; with a client, each Dask
    worker's threads). mesh_cache_mb: the meshes kept loaded (default 1024, per process).
    """
    out = os.path.abspath(_path("out_dir", out_dir))
    index, count = _shard(shard)
    threads = _whole("workers", workers, 0, 1)
    cache_bytes = _cache_bytes(mesh_cache_mb)
    source = _source(jobs)
    if client is not None:
        if not all(hasattr(client, name) for name in ("map", "gather", "scheduler_info")):
            raise _usage(f"client: expected a distributed.Client, got {client!r}")
        return _run_on(client, source, out, force, (index, count), threads, cache_bytes, stats)
    lines = _shadelab._run_batch(source, out, bool(force), threads, index, count, cache_bytes,
                                 bool(stats))
    import json

    return [json.loads(line) for line in lines]
