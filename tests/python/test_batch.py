"""shadelab.batch() without a client: the C++ runner of `shadelab batch`, so the same images
(those of `shadelab render`) and the same report, from dicts of Python values or a jobs file."""

import json
import os
import signal
import threading

import numpy as np
import pytest

import shadelab
from conftest import ASSIMP_MODELS, BUNNY, cli_error_message, files_of, report_file, run_cli

SPIDER = str(ASSIMP_MODELS / "OBJ" / "spider.obj")


def python_jobs():
    """Jobs as a Python user writes them: tuples, NumPy values, bools, a Light, paths."""
    return [
        {"mesh": BUNNY, "size": (96, 72), "azimuth": 30, "output": "bunny/a30.png"},
        {"mesh": BUNNY, "size": np.array([96, 72]), "azimuth": np.float32(120.5),
         "shading": "gouraud", "two_sided": False, "output": "bunny/a120.png",
         "depth": "bunny/a120_depth.npy"},
        {"mesh": "sphere:16:32", "size": "64x64", "ks": 0.8, "shininess": 64,
         "light": [shadelab.Light(position=(2, 3, 4), diffuse=(1, 0.5, 0.25)), "position=-2,1,3"],
         "output": "sphere.png"},
        {"mesh": SPIDER, "size": (80, 60), "eye": (3, 2, 5), "target": [0, 0, 0],
         "background": (0.1, 0.2, 0.3, 1.0), "ssaa": 2.0, "output": "spider.jpg",
         "quality": 80, "srgb": None},
    ]


def jsonl_jobs():
    """The same jobs as a JSON Lines file holds them (the CLI's text forms and JSON arrays)."""
    return [
        {"mesh": str(BUNNY), "size": "96x72", "azimuth": 30, "output": "bunny/a30.png"},
        {"mesh": str(BUNNY), "size": [96, 72], "azimuth": "120.5", "shading": "gouraud",
         "two-sided": "off", "output": "bunny/a120.png", "depth": "bunny/a120_depth.npy"},
        {"mesh": "sphere:16:32", "size": [64, 64], "ks": 0.8, "shininess": "64",
         "light": [{"position": [2, 3, 4], "diffuse": "1,0.5,0.25"}, "position=-2,1,3"],
         "output": "sphere.png"},
        {"mesh": str(SPIDER), "size": "80x60", "eye": "3,2,5", "target": "0,0,0",
         "background": [0.1, 0.2, 0.3, 1], "ssaa": 2, "output": "spider.jpg", "quality": 80},
    ]


# `shadelab render` command lines of the same jobs (-o added).
CLI_ARGS = [
    [BUNNY, "--size", "96x72", "--azimuth", "30"],
    [BUNNY, "--size", "96x72", "--azimuth", "120.5", "--shading", "gouraud", "--two-sided",
     "off", "--depth", "DIR/bunny/a120_depth.npy"],
    ["sphere:16:32", "--size", "64x64", "--ks", "0.8", "--shininess", "64", "--light",
     "position=2,3,4 diffuse=1,0.5,0.25", "--light", "position=-2,1,3"],
    [SPIDER, "--size", "80x60", "--eye", "3,2,5", "--target", "0,0,0", "--background",
     "0.1,0.2,0.3,1", "--ssaa", "2", "--quality", "80"],
]
OUTPUTS = ["bunny/a30.png", "bunny/a120.png", "sphere.png", "spider.jpg"]


def without_times(reports):
    return [{k: v for k, v in r.items() if k not in ("ms", "stats")} for r in reports]


def write_jsonl(path, jobs):
    path.write_text("".join(json.dumps(job) + "\n" for job in jobs), encoding="utf-8")


def test_dicts_a_jsonl_file_and_the_cli_batch_give_the_render_bytes(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    from_dicts = shadelab.batch(python_jobs(), tmp_path / "dicts")
    jobs_file = tmp_path / "jobs.jsonl"
    write_jsonl(jobs_file, jsonl_jobs())
    from_file = shadelab.batch(str(jobs_file), tmp_path / "file")
    run = run_cli("batch", jobs_file, "-o", tmp_path / "cli", "--quiet")
    assert run.code == 0, run.stderr

    expected = [{"job": i, "output": out, "status": "ok", "error": None}
                for i, out in enumerate(OUTPUTS)]
    assert without_times(from_dicts) == expected
    assert without_times(from_file) == expected
    assert without_times(report_file(tmp_path / "dicts")) == expected
    assert without_times(report_file(tmp_path / "cli")) == expected
    assert all(r["ms"] > 0 for r in from_dicts)

    dicts, file, cli = (files_of(tmp_path / name) for name in ("dicts", "file", "cli"))
    for files in (dicts, file, cli):
        del files["report.jsonl"]
    assert sorted(dicts) == sorted(OUTPUTS + ["bunny/a120_depth.npy"])
    assert dicts == file == cli

    render_dir = tmp_path / "render"
    for args, output in zip(CLI_ARGS, OUTPUTS):
        (render_dir / output).parent.mkdir(parents=True, exist_ok=True)
        args = [str(a).replace("DIR", str(render_dir)) for a in args]
        run = run_cli("render", *args, "-o", render_dir / output)
        assert run.code == 0, run.stderr
    assert files_of(render_dir) == dicts


def cli_message(*args):
    """The message of `shadelab render ARGS` failing (what a job's error says after its name)."""
    run = run_cli("render", *args)
    assert run.code != 0
    return cli_error_message(run.stderr)


def test_a_bad_job_is_a_report_entry_and_the_others_are_rendered(tmp_path):
    jobs = [
        {"mesh": "sphere:8:16", "size": (32, 32), "output": "good.png"},
        {"mesh": str(tmp_path / "missing.obj"), "output": "missing.png"},
        {"mesh": "cube", "shinyness": 3, "output": "typo.png"},
        {"mesh": "cube", "shading": "smooth", "output": "value.png"},
        {"mesh": "cube", "size": (32, 32)},
        {"mesh": "cube", "size": (32, 32), "output": "../escape.png"},
        {"mesh": "cube", "size": (32, 32), "output": "good.png"},
        {"mesh": "torus:1:0.3", "size": (32, 32), "output": "last.png"},
    ]
    reports = shadelab.batch(jobs, tmp_path / "out")
    assert [r["status"] for r in reports] == ["ok"] + ["error"] * 6 + ["ok"]
    assert [r["job"] for r in reports] == list(range(8))
    errors = [r["error"] for r in reports]
    assert errors[0] is None and errors[7] is None
    # The CLI's messages, after the job's name.
    out = tmp_path / "x.png"
    assert errors[1] == "jobs[1]: " + cli_message(tmp_path / "missing.obj", "-o", out)
    assert errors[2] == "jobs[2]: " + cli_message("cube", "--shinyness", "3", "-o", out)
    assert "did you mean '--shininess'" in errors[2]
    assert errors[3] == "jobs[3]: " + cli_message("cube", "--shading", "smooth", "-o", out)
    assert errors[4].startswith("jobs[4]: missing \"output\"")
    assert errors[5] == (f"jobs[5]: output '../escape.png' leaves the batch folder "
                         f"{tmp_path / 'out'}")
    assert errors[6] == "jobs[6]: output 'good.png' is also the output of jobs[0] (job 0)"
    assert sorted(files_of(tmp_path / "out")) == ["good.png", "last.png", "report.jsonl"]
    assert report_file(tmp_path / "out") == reports


def test_a_rerun_skips_done_jobs_and_force_redoes_them(tmp_path):
    jobs = [{"mesh": "cube", "size": (24, 24), "azimuth": a, "output": f"{a}.png"}
            for a in (0, 45, 90)]
    first = shadelab.batch(jobs, tmp_path)
    assert [r["status"] for r in first] == ["ok"] * 3
    os.remove(tmp_path / "45.png")
    again = shadelab.batch(jobs, tmp_path)
    assert [r["status"] for r in again] == ["skipped", "ok", "skipped"]
    forced = shadelab.batch(jobs, tmp_path, force=True)
    assert [r["status"] for r in forced] == ["ok"] * 3
    # One line per job in the rewritten report, the last run's.
    assert without_times(report_file(tmp_path)) == without_times(forced)


def test_shards_are_disjoint_and_together_the_whole_batch(tmp_path):
    jobs = [{"mesh": "sphere:6:12", "size": (16, 16), "azimuth": a, "output": f"{a}.png"}
            for a in range(0, 70, 10)]
    whole = shadelab.batch(jobs, tmp_path / "whole")
    parts = [shadelab.batch(jobs, tmp_path / "shards", shard=shard)
             for shard in ((0, 3), "1/3", [2, 3])]
    assert [[r["job"] for r in part] for part in parts] == [[0, 3, 6], [1, 4], [2, 5]]
    assert files_of(tmp_path / "shards").keys() == files_of(tmp_path / "whole").keys()
    lines = report_file(tmp_path / "shards")
    assert sorted(r["job"] for r in lines) == list(range(7))
    assert without_times(sorted(lines, key=lambda r: r["job"])) == without_times(whole)
    assert {k: v for k, v in files_of(tmp_path / "shards").items() if k != "report.jsonl"} == {
        k: v for k, v in files_of(tmp_path / "whole").items() if k != "report.jsonl"}


def test_stats_say_where_the_time_went(tmp_path):
    jobs = [{"mesh": str(BUNNY), "size": (40, 30), "azimuth": a, "output": f"{a}.png"}
            for a in (0, 90)]
    reports = shadelab.batch(jobs, tmp_path, stats=True, workers=1)
    triangles = len(shadelab.load_mesh(BUNNY))
    for r in reports:
        stats = r["stats"]
        assert {"load_ms", "render_ms", "write_ms"} <= stats.keys()
        assert all(stats[k] >= 0 for k in ("load_ms", "render_ms", "write_ms"))
        assert stats["triangles"] == triangles
        assert 0 < stats["pixels_shaded"] <= 40 * 30
    assert "stats" not in shadelab.batch(jobs, tmp_path / "plain")[0]


def test_a_bad_jobs_file_or_argument_raises(tmp_path):
    with pytest.raises(shadelab.InputError, match="missing.jsonl"):
        shadelab.batch(tmp_path / "missing.jsonl", tmp_path / "out")
    with pytest.raises(shadelab.UsageError, match="jsonl"):
        shadelab.batch(tmp_path / "jobs.csv", tmp_path / "out")
    with pytest.raises(shadelab.UsageError, match=r"jobs\[1\]"):
        shadelab.batch([{"output": "a.png"}, "b.png"], tmp_path / "out")
    with pytest.raises(shadelab.UsageError, match="one job"):
        shadelab.batch({"output": "a.png"}, tmp_path / "out")
    with pytest.raises(shadelab.UsageError, match="shard"):
        shadelab.batch([], tmp_path / "out", shard=(2, 2))
    with pytest.raises(shadelab.UsageError, match="workers"):
        shadelab.batch([], tmp_path / "out", workers=0)
    with pytest.raises(shadelab.UsageError, match=r"jobs\[0\] mesh"):
        shadelab.batch([{"mesh": shadelab.load_mesh("cube"), "output": "a.png"}], tmp_path)
    with pytest.raises(shadelab.UsageError, match="client: expected a distributed.Client"):
        shadelab.batch([], tmp_path / "out", client="tcp://127.0.0.1:8786")
    with pytest.raises(TypeError):
        shadelab.batch([], tmp_path, force=True, stat=True)  # a misspelt keyword
    # Nothing was rendered by the refused calls.
    assert not (tmp_path / "out").exists() or sorted(os.listdir(tmp_path / "out")) in (
        [], ["report.jsonl"])


SWEEP = """
mesh = ["sphere:8:16", "{bunny}"]
output = "{{mesh}}/{{azimuth}}_{{shininess}}.png"
[options]
size = [40, 30]
ks = 0.6
[views]
azimuth = [0, 90]
[sweep]
shininess = [4, 64]
"""


def test_a_sweep_file_gives_the_cli_batch(tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(SWEEP.format(bunny=BUNNY), encoding="utf-8")
    reports = shadelab.batch(sweep, tmp_path / "py")
    run = run_cli("batch", sweep, "-o", tmp_path / "cli", "--quiet")
    assert run.code == 0, run.stderr
    assert [r["output"] for r in reports] == [
        f"{mesh}/{azimuth}_{n}.png" for mesh in ("sphere-8-16", "bunny") for azimuth in (0, 90)
        for n in (4, 64)]
    assert without_times(reports) == without_times(report_file(tmp_path / "cli"))
    assert files_of(tmp_path / "py").keys() == files_of(tmp_path / "cli").keys()
    py, cli = files_of(tmp_path / "py"), files_of(tmp_path / "cli")
    del py["report.jsonl"], cli["report.jsonl"]
    assert py == cli and len(py) == 8


def test_ctrl_c_stops_a_batch_between_jobs_and_a_rerun_finishes_it(tmp_path):
    # The first job's mesh is a named pipe: its worker blocks reading it until the feeder,
    # whose open() returns only once the worker has opened it, has sent Ctrl-C (SIGINT) and then
    # the mesh. The batch stops when that job is done, as a Ctrl-C at any moment would.
    fifo = tmp_path / "wait.obj"
    os.mkfifo(fifo)
    # The other worker is busy with a bunny meanwhile: stopping must wait for its job.
    jobs = [{"mesh": str(fifo), "size": (16, 16), "output": "first.png"}] + [
        {"mesh": str(BUNNY), "size": (64, 64), "azimuth": i, "output": f"{i}.png"}
        for i in range(100)]

    def feed():
        with open(fifo, "w", encoding="ascii") as mesh:
            os.kill(os.getpid(), signal.SIGINT)
            mesh.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")

    feeder = threading.Thread(target=feed)
    feeder.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            shadelab.batch(jobs, tmp_path / "out", workers=2)
    finally:
        feeder.join()
    names = os.listdir(tmp_path / "out")
    assert "first.png" in names and len(names) < 50
    assert not any(".tmp." in name for name in names)
    # The rerun skips what the interrupted one finished and renders the rest.
    reports = shadelab.batch(jobs, tmp_path / "out", workers=2)
    assert reports[0]["status"] == "skipped"
    assert {r["status"] for r in reports[1:]} <= {"ok", "skipped"}
    assert sorted(os.listdir(tmp_path / "out")) == sorted(
        ["first.png", "report.jsonl"] + [f"{i}.png" for i in range(100)])


def test_a_sweep_with_a_sheet_writes_the_cli_contact_sheet(tmp_path):
    sweep = tmp_path / "sheet.toml"
    sweep.write_text('mesh = "sphere:12:24"\n[options]\nsize = [48, 40]\n'
                     "[sweep]\nks = [0.2, 0.8]\nshininess = [4, 64]\n[sheet]\n"
                     'title = "k_s against n"\n', encoding="utf-8")
    reports = shadelab.batch(sweep, tmp_path / "py")
    run = run_cli("batch", sweep, "-o", tmp_path / "cli", "--quiet")
    assert run.code == 0, run.stderr
    assert [r["status"] for r in reports] == ["ok"] * 4
    assert without_times(reports) == without_times(report_file(tmp_path / "cli"))
    py, cli = files_of(tmp_path / "py"), files_of(tmp_path / "cli")
    assert sorted(py) == ["report.jsonl", "sheet.png"]
    assert py["sheet.png"] == cli["sheet.png"]
    # Its panels are in no file: a rerun keeps the sheet and renders nothing.
    assert shadelab.batch(sweep, tmp_path / "py") == []
    assert files_of(tmp_path / "py")["sheet.png"] == py["sheet.png"]
