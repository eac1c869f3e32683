"""shadelab.batch(client=...): a Dask LocalCluster of two worker processes on 127.0.0.1 gives the
images and report of the local batch, each worker loading a mesh once for all its jobs."""

import os
from pathlib import Path

# Debian's python3-distributed (scripts/setup.sh installs it): imported, not skipped, so that a
# machine without it fails here rather than passing untested.
import distributed
import pytest

import shadelab
from conftest import ASSIMP_MODELS, BUNNY, files_of, report_file
from shadelab import _batch

SPIDER = str(ASSIMP_MODELS / "OBJ" / "spider.obj")
# Debian's tornado 6.2 under Python 3.11, as distributed 2022.12 starts its loop; not ours.
pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    """Two worker processes (spawned: they import shadelab through the PYTHONPATH CTest sets),
    one thread each, no dashboard; closed, workers and all, at the end."""
    space = tmp_path_factory.mktemp("dask")
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                       host="127.0.0.1", dashboard_address=None,
                                       local_directory=str(space))
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()
    assert client.status == "closed" and cluster.status.name == "closed"


def jobs():
    """Two meshes seen from six sides each, interleaved (so grouping by mesh matters), a job
    that fails, and one repeating the first job's output (in another chunk: the client finds
    it, as the local runner does over the whole list)."""
    views = []
    for azimuth in range(0, 360, 60):
        for mesh in (BUNNY, SPIDER):
            views.append({"mesh": mesh, "size": (64, 48), "azimuth": azimuth,
                          "output": f"{Path(mesh).stem}/{azimuth}.png"})
    views.insert(5, {"mesh": "cube", "shading": "smooth", "output": "bad.png"})
    views.append({"mesh": "cube", "size": (8, 8), "output": "bunny/./0.png"})
    return views


def jobs_of(dicts):
    """The C++ jobs of dicts, as the client expands them."""
    return _batch._source(dicts).jobs()


def entries(reports):
    return {(r["job"], r["output"], r["status"], r["error"]) for r in reports}


def test_two_workers_give_the_local_batch_images_and_report(client, tmp_path):
    assert len(client.scheduler_info()["workers"]) == 2
    local = shadelab.batch(jobs(), tmp_path / "local", stats=True)
    loads_before = client.run(_batch._worker_loads)
    dask = shadelab.batch(jobs(), tmp_path / "dask", client=client, stats=True)
    loads_after = client.run(_batch._worker_loads)

    assert [r["job"] for r in dask] == list(range(len(jobs())))
    assert entries(dask) == entries(local)
    assert entries(report_file(tmp_path / "dask")) == entries(local)
    assert [r["job"] for r in report_file(tmp_path / "dask")] == list(range(len(jobs())))
    assert [r["job"] for r in dask if r["status"] == "error"] == [5, 13]
    assert dask[13]["error"] == "jobs[13]: output 'bunny/0.png' is also the output of jobs[0] (job 0)"
    assert files_of(tmp_path / "dask").keys() == files_of(tmp_path / "local").keys()
    local_files, dask_files = files_of(tmp_path / "local"), files_of(tmp_path / "dask")
    del local_files["report.jsonl"], dask_files["report.jsonl"]
    assert dask_files == local_files and len(dask_files) == 12

    # Each worker process keeps its runner between chunks: a mesh is read at most once per
    # worker, though each mesh's six jobs went out in three chunks.
    chunks = _batch._chunks(jobs_of(jobs()), 2 * _batch._CHUNKS_PER_WORKER)
    assert sum(any(job.group_key == str(BUNNY) for job in chunk) for chunk in chunks) >= 3
    assert set(loads_after) == set(loads_before)
    loaded = {worker: loads_after[worker] - loads_before[worker] for worker in loads_after}
    print("meshes loaded per worker:", loaded)
    assert all(count <= 2 for count in loaded.values()), loaded
    assert sum(loaded.values()) >= 2, loaded


def test_a_rerun_on_the_cluster_skips_and_rewrites_one_line_per_job(client, tmp_path):
    first = shadelab.batch(jobs(), tmp_path, client=client)
    again = shadelab.batch(jobs(), tmp_path, client=client)
    assert [r["status"] for r in again] == [
        "error" if r["status"] == "error" else "skipped" for r in first]
    assert [r["job"] for r in report_file(tmp_path)] == list(range(len(jobs())))
    assert entries(report_file(tmp_path)) == entries(again)
    # DIR holds the outputs and the report, nothing else (no temporary file of the report).
    assert sorted(os.listdir(tmp_path)) == ["bunny", "report.jsonl", "spider"]


def test_jobs_are_chunked_by_mesh_in_order_of_first_use():
    class Job:
        def __init__(self, index, key):
            self.index, self.group_key = index, key

    keys = "abacbcaab"
    chunks = _batch._chunks([Job(i, k) for i, k in enumerate(keys)], 3)
    assert [[job.index for job in chunk] for chunk in chunks] == [[0, 2, 6], [7, 1, 4], [8, 3, 5]]
    # One chunk per job at most, and never an empty chunk.
    assert len(_batch._chunks([Job(0, "a")], 8)) == 1
    assert _batch._chunks([], 8) == []


def test_a_sweep_with_a_sheet_is_refused_on_a_cluster(client, tmp_path):
    sweep = tmp_path / "sheet.toml"
    sweep.write_text('mesh = "sphere:8:16"\n[options]\nsize = [16, 16]\n'
                     "[sweep]\nshininess = [4, 64]\n[sheet]\ncolumns = \"shininess\"\n",
                     encoding="utf-8")
    with pytest.raises(shadelab.UsageError, match=r"a sweep with a \[sheet\] is composed in one "
                                                  r"process.*without client="):
        shadelab.batch(sweep, tmp_path / "out", client=client)
    assert not (tmp_path / "out").exists()


def test_shards_on_the_cluster_append_to_one_report(client, tmp_path):
    whole = shadelab.batch(jobs(), tmp_path / "whole")
    parts = [shadelab.batch(jobs(), tmp_path / "shards", client=client, shard=(i, 2))
             for i in (0, 1)]
    assert [[r["job"] for r in part] for part in parts] == [list(range(0, 14, 2)),
                                                            list(range(1, 14, 2))]
    lines = report_file(tmp_path / "shards")
    assert len(lines) == 14 and entries(lines) == entries(whole)
    shards, local = files_of(tmp_path / "shards"), files_of(tmp_path / "whole")
    del shards["report.jsonl"], local["report.jsonl"]
    assert shards == local


def test_a_whole_batch_refuses_a_folder_another_batch_holds(client, tmp_path):
    import fcntl

    tmp_path.joinpath("out").mkdir()
    held = os.open(tmp_path / "out", os.O_RDONLY | os.O_DIRECTORY)
    try:
        fcntl.flock(held, fcntl.LOCK_SH)  # as a shard of `shadelab batch` holds it
        with pytest.raises(shadelab.UsageError, match="another shadelab batch is running"):
            shadelab.batch(jobs(), tmp_path / "out", client=client)
        # Shards share it.
        reports = shadelab.batch(jobs()[:4], tmp_path / "out", client=client, shard=(0, 2))
        assert [(r["job"], r["status"]) for r in reports] == [(0, "ok"), (2, "ok")]
    finally:
        os.close(held)
