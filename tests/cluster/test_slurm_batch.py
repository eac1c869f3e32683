"""A sharded batch on a real Slurm: examples/slurm/batch.sbatch submitted as an array job to a
single-node cluster this test starts itself (slurm_cluster.py), against the same jobs rendered
by one local, unsharded `shadelab batch`: the same images byte for byte, the same report (as
the set of (job, output, status, error); order and milliseconds differ), and a failing job
failing in both.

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
        assert running.processes_left() == [], "job processes outlived the cluster"
        pgrep = subprocess.run(["pgrep", "-a", "-f", str(root)], capture_output=True, text=True)
        assert pgrep.returncode == 1, f"processes of the cluster still running:\n{pgrep.stdout}"
    finally:
        shutil.rmtree(root, ignore_errors=True)


def write_jobs(folder):
    """A jobs file of 32 jobs over five meshes (one given relative to the file), three views and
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


def test_array_job_renders_what_a_local_batch_renders(cluster, tmp_path):
    jobs, job_count = write_jobs(tmp_path / "jobs")

    local = tmp_path / "local"
    run = subprocess.run(
        [CLI, "batch", jobs, "-o", local], capture_output=True, text=True, timeout=60, check=False
    )
    # 3: the batch went on past its failed jobs and says some failed.
    assert run.returncode == 3, run.stderr

    # Submitted from another folder than the jobs file's: paths in it stay relative to it.
    work = tmp_path / "work"
    (work / "logs").mkdir(parents=True)
    sharded = tmp_path / "sharded"
    started = time.monotonic()
    submit = cluster.run(
        "sbatch",
        "--wait",
        f"--array=0-{SHARDS - 1}",
        # The example asks for 4 CPUs a task; this node has 2, one per task.
        "--cpus-per-task=1",
        f"--chdir={work}",
        f"--output={work / 'logs' / '%a.log'}",
        JOB_SCRIPT,
        check=False,
        env=cluster.env({"JOBS": str(jobs), "OUT": str(sharded), "SHADELAB": CLI}),
    )
    waited = time.monotonic() - started
    logs = "\n".join(
        f"--- {p.name}\n{p.read_text()}" for p in sorted((work / "logs").glob("*.log"))
    )
    # sbatch --wait exits with the highest exit status of the array's tasks: the shards holding
    # the failed jobs exit 3, as the local batch did.
    assert submit.returncode == 3, f"{submit.stdout}{submit.stderr}\n{logs}"
    # Each task rendered its own shard: job I, I + 4, ... (SHARDS defaults to the array's size),
    # and its log has the shard's summary line.
    failing = {7, 20}
    for shard in range(SHARDS):
        indices = range(shard, job_count, SHARDS)
        bad = len(failing.intersection(indices))
        summary = f"{len(indices)} jobs: {len(indices) - bad} ok, {bad} failed, 0 skipped in "
        log = (work / "logs" / f"{shard}.log").read_text()
        assert summary in log, f"shard {shard} did not print '{summary}':\n{logs}"

    local_images, sharded_images = images(local), images(sharded)
    assert len(local_images) == job_count - 2
    assert sharded_images.keys() == local_images.keys()
    for name, data in local_images.items():
        assert sharded_images[name] == data, f"{name} differs between the shards and local"

    # The shards appended to one report.jsonl: each job once (the shards are disjoint and
    # together complete), with the same outcome and message as in the local report.
    local_report, sharded_report = report_lines(local), report_lines(sharded)
    assert sorted(r["job"] for r in sharded_report) == list(range(job_count))
    assert report_set(sharded_report) == report_set(local_report)
    failed = {(r["job"], r["output"]) for r in sharded_report if r["status"] == "error"}
    assert failed == {(7, "missing.png"), (20, "bad/option.png")}
    errors = {r["job"]: r["error"] for r in sharded_report}
    # Messages name the jobs file as given and the job's line.
    assert errors[7].startswith(f"{jobs}:8: ") and "missing.obj" in errors[7], errors[7]
    assert errors[20].startswith(f"{jobs}:21: ") and "glossy" in errors[20], errors[20]

    print(f"cluster up in {cluster.start_s:.2f} s; {SHARDS} shards of {job_count} jobs "
          f"through sbatch --wait in {waited:.2f} s")
