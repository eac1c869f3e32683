"""A sharded batch on a real Slurm: examples/slurm/batch.sbatch submitted as an array job to a
single-node cluster this test starts itself (slurm_cluster.py), against the same jobs rendered
by one local, unsharded `shadelab batch`: the same images byte for byte, the same report (as
the set of (job, output, status, error); order and milliseconds differ), and a failing job
failing in both; then one shard resubmitted, as examples/slurm/README.md says to rerun one.

CTest sets SHADELAB_CLI and SHADELAB_SOURCE_DIR; run by hand, the test finds both from this
file's place in the checkout. Without Slurm's or MUNGE's programs the test is skipped and says
which are missing; any other failure (a daemon that does not start, a job that does not run)
fails it.
"""

import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path
from typing import NamedTuple

import pytest

from slurm_cluster import SlurmCluster, missing_binaries

SOURCE_DIR = Path(os.environ.get("SHADELAB_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SHADELAB_CLI", str(SOURCE_DIR / "build" / "release" / "shadelab"))
JOB_SCRIPT = SOURCE_DIR / "examples" / "slurm" / "batch.sbatch"
DATA_DIR = SOURCE_DIR / "tests" / "data"
# Debian's glmark2-data and assimp-testmodels (scripts/setup.sh).
BUNNY = Path("/usr/share/glmark2/models/bunny.obj")
WUSON = Path("/usr/share/assimp/models/OFF/Wuson.off")

SHARDS = 4
# An array of a few tasks ends within seconds; a hung one fails the test with the job states.
SBATCH_TIMEOUT_S = 40


@pytest.fixture(scope="module")
def cluster():
    """A running single-node Slurm; on the way out, its daemons stopped and nothing of it left
    running."""
    missing = missing_binaries()
    if missing:
        pytest.skip(
            f"Slurm/MUNGE programs not installed: {', '.join(missing)} "
            "(Debian packages slurm-wlm and munge)"
        )
    # Its own short folder rather than pytest's: Unix socket paths (munged's, slurmd's) are
    # limited to 107 bytes.
    root = Path(tempfile.mkdtemp(prefix="shadelab-slurm-"))
    try:
        with SlurmCluster(root / "cluster") as running:
            yield running
        # Every job process ended with its job (or scancel), none had to be killed, and no
        # daemon or job of the cluster is left.
        assert running.killed == [], f"job processes outlived the daemons: {running.killed}"
        assert running.processes_left() == []
        pgrep = subprocess.run(["pgrep", "-a", "-f", str(root)], capture_output=True, text=True)
        assert pgrep.returncode == 1, f"processes of the cluster still running:\n{pgrep.stdout}"
    finally:
        shutil.rmtree(root, ignore_errors=True)


def write_jobs(folder):
    """A jobs file of 30 jobs over five meshes (one given relative to the file), three views and
    two shading modes, plus two that fail: a missing mesh and a bad option value."""
    folder.mkdir(parents=True)
    shutil.copy(DATA_DIR / "good" / "cube_binary.stl", folder / "cube.stl")
    meshes = {
        "bunny": str(BUNNY),
        "wuson": str(WUSON),
        "cube": "cube.stl",
        "sphere": "sphere:12:24",
        "torus": "torus:1:0.3",
    }
    jobs = []
    for name, mesh in meshes.items():
        for azimuth in (0, 60, 135):
            for shading in ("gouraud", "phong"):
                jobs.append(
                    {
                        "mesh": mesh,
                        "size": "64x48",
                        "azimuth": azimuth,
                        "elevation": 20,
                        "shading": shading,
                        "output": f"{name}/{shading}_{azimuth}.png",
                    }
                )
    jobs.insert(7, {"mesh": "missing.obj", "size": "64x48", "output": "missing.png"})
    jobs.insert(20, {"mesh": "sphere:8:16", "shading": "glossy", "output": "bad/option.png"})
    path = folder / "jobs.jsonl"
    path.write_text("".join(json.dumps(job) + "\n" for job in jobs))
    return path, len(jobs)


def images(folder):
    """Every file under folder but the report, by relative path, with its bytes."""
    return {
        str(p.relative_to(folder)): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.name != "report.jsonl"
    }


def report_lines(folder):
    return [json.loads(line) for line in (folder / "report.jsonl").read_text().splitlines()]


def report_set(lines):
    return {(r["job"], r["output"], r["status"], r["error"]) for r in lines}


class Submitted(NamedTuple):
    returncode: int  # sbatch --wait's: the highest exit status of the tasks
    logs: dict  # array task index -> its log's text
    seconds: float
    context: str  # sbatch's output and the tasks' logs, for failure messages


def submit(cluster, work, array, **settings):
    """Submits the example job script as an array job from the folder work and waits for it;
    settings are its variables (JOBS, OUT, SHARDS ...). Its tasks' logs go to work/logs/."""
    logs = work / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    for old in logs.glob("*.log"):
        old.unlink()
    started = time.monotonic()
    try:
        result = cluster.run(
            "sbatch",
            "--wait",
            f"--array={array}",
            # The example asks for 4 CPUs a task; this node has 2, one per task.
            "--cpus-per-task=1",
            f"--chdir={work}",
            f"--output={logs / '%a.log'}",
            JOB_SCRIPT,
            check=False,
            timeout=SBATCH_TIMEOUT_S,
            env=cluster.env({"SHADELAB": CLI, **{k: str(v) for k, v in settings.items()}}),
        )
    except subprocess.TimeoutExpired:
        # Why the tasks did not run or end: their states, and the node's (drained, down ...).
        queue = cluster.run("squeue", "--all", "--format=%i %T %r", check=False).stdout
        nodes = cluster.run("sinfo", "--Node", "--long", check=False).stdout
        pytest.fail(f"sbatch --wait still waiting after {SBATCH_TIMEOUT_S} s\n{queue}\n{nodes}")
    seconds = time.monotonic() - started
    texts = {int(p.stem): p.read_text() for p in logs.glob("*.log")}
    context = f"{result.stdout}{result.stderr}" + "".join(
        f"\n--- task {i}\n{text}" for i, text in sorted(texts.items())
    )
    return Submitted(result.returncode, texts, seconds, context)


class FirstRun(NamedTuple):
    jobs: Path
    job_count: int
    local: Path
    sharded: Path
    local_code: int
    submitted: Submitted
    context: str  # the local batch's and sbatch's output, the tasks' logs


@pytest.fixture(scope="module")
def first_run(cluster, tmp_path_factory):
    """The jobs rendered twice: by one local, unsharded batch, and as an array of SHARDS tasks
    submitted from another folder than the jobs file's (paths in it stay relative to it)."""
    tmp = tmp_path_factory.mktemp("first_run")
    jobs, job_count = write_jobs(tmp / "jobs")
    local = tmp / "local"
    run = subprocess.run(
        [CLI, "batch", jobs, "-o", local], capture_output=True, text=True, timeout=60, check=False
    )
    sharded = tmp / "sharded"
    submitted = submit(cluster, tmp / "work", f"0-{SHARDS - 1}", JOBS=jobs, OUT=sharded)
    print(
        f"cluster up in {cluster.start_s:.2f} s; {SHARDS} shards of {job_count} jobs "
        f"through sbatch --wait in {submitted.seconds:.2f} s"
    )
    context = f"local batch:\n{run.stderr}\nsbatch:\n{submitted.context}"
    return FirstRun(jobs, job_count, local, sharded, run.returncode, submitted, context)


FAILING = {7: "missing.png", 20: "bad/option.png"}


def test_array_job_renders_what_a_local_batch_renders(first_run):
    run = first_run
    # 3: the batch went on past its failed jobs and says some failed. sbatch --wait exits with
    # the highest exit status of the array's tasks: the shards holding those jobs exit 3 too.
    assert run.local_code == 3, run.context
    assert run.submitted.returncode == 3, run.context
    # Each task rendered its own shard: jobs I, I + 4, ... (SHARDS defaults to the array's
    # size), and its log has the shard's summary line.
    assert sorted(run.submitted.logs) == list(range(SHARDS)), run.context
    for shard in range(SHARDS):
        indices = range(shard, run.job_count, SHARDS)
        bad = len(set(FAILING).intersection(indices))
        summary = f"{len(indices)} jobs: {len(indices) - bad} ok, {bad} failed, 0 skipped in "
        assert summary in run.submitted.logs[shard], f"shard {shard}: no '{summary}'\n{run.context}"

    local_images, sharded_images = images(run.local), images(run.sharded)
    assert len(local_images) == run.job_count - len(FAILING)
    assert sharded_images.keys() == local_images.keys()
    for name, data in local_images.items():
        assert sharded_images[name] == data, f"{name} differs between the shards and local"

    # The shards appended to one report.jsonl: each job once (the shards are disjoint and
    # together complete), with the same outcome and message as in the local report.
    local_report, sharded_report = report_lines(run.local), report_lines(run.sharded)
    assert sorted(r["job"] for r in sharded_report) == list(range(run.job_count))
    assert report_set(sharded_report) == report_set(local_report)
    failed = {r["job"]: r["output"] for r in sharded_report if r["status"] == "error"}
    assert failed == FAILING
    errors = {r["job"]: r["error"] for r in sharded_report}
    # Messages name the jobs file as given and the job's line.
    assert errors[7].startswith(f"{run.jobs}:8: ") and "missing.obj" in errors[7], errors[7]
    assert errors[20].startswith(f"{run.jobs}:21: ") and "glossy" in errors[20], errors[20]


def test_resubmitted_shard_renders_only_its_missing_jobs(cluster, first_run, tmp_path):
    # The README's recipe: the missing mesh supplied, only the task of its shard resubmitted,
    # SHARDS keeping N (else a one-task array would be shard 3 of 1).
    jobs_dir = tmp_path / "jobs"
    shutil.copytree(first_run.jobs.parent, jobs_dir)
    shutil.copy(DATA_DIR / "good" / "quad.obj", jobs_dir / "missing.obj")
    out = tmp_path / "sharded"
    shutil.copytree(first_run.sharded, out)
    before = images(out)
    lines_before = len(report_lines(out))

    shard = 7 % SHARDS
    submitted = submit(
        cluster, tmp_path / "work", str(shard), JOBS=jobs_dir / "jobs.jsonl", OUT=out, SHARDS=SHARDS
    )
    assert submitted.returncode == 0, submitted.context
    indices = range(shard, first_run.job_count, SHARDS)
    summary = f"{len(indices)} jobs: 1 ok, 0 failed, {len(indices) - 1} skipped in "
    assert summary in submitted.logs.get(shard, ""), submitted.context

    after = images(out)
    assert after.keys() == before.keys() | {"missing.png"}
    assert all(after[name] == data for name, data in before.items())
    expected = subprocess.run(
        [CLI, "render", jobs_dir / "missing.obj", "--size", "64x48", "-o", tmp_path / "alone.png"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert expected.returncode == 0, expected.stderr
    assert after["missing.png"] == (tmp_path / "alone.png").read_bytes()

    # The resubmitted shard appended its lines: the job now rendered, the rest skipped.
    new_lines = report_lines(out)[lines_before:]
    assert {(r["job"], r["status"]) for r in new_lines} == {
        (i, "ok" if i == 7 else "skipped") for i in indices
    }
