"""Runs the Python benchmark of issue 21 and prints its Markdown results on standard output
(progress on standard error). Started by run.sh, which finds the binaries, installs missing
competitors and starts the one Xvfb the X-only competitors draw to (DISPLAY).

Every measurement is set against other software in the same run: rounds alternate or rotate the
sides, so that a drift of the shared machine's speed falls on all of them alike, and the figures
are medians over repeats."""

import argparse
import json
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import scene  # noqa: E402
from bench_common import busy_ticks, loadavg, log, process_ticks, row, rule  # noqa: E402

VERSIONS = """
import json, sys, numpy, moderngl
r = dict(python=sys.version.split()[0], numpy=numpy.__version__, moderngl=moderngl.__version__)
try:
    import open3d; r["open3d"] = open3d.__version__
except Exception as e: r["open3d"] = "not importable: %s" % e
try:
    import vtkmodules.vtkCommonCore as c; r["vtk"] = c.vtkVersion.GetVTKVersion()
except Exception as e: r["vtk"] = "not importable: %s" % e
try:
    import shadelab; r["shadelab_file"] = shadelab.__file__
except Exception as e: r["shadelab_error"] = str(e)
print(json.dumps(r))
"""

EGL_PROBE = """
import moderngl
c = moderngl.create_standalone_context(require=330, backend="egl")
print(c.info["GL_RENDERER"] + ", " + c.info["GL_VERSION"])
"""

# The share of each PNG's pixels that are not black (the background), read with Open3D's PNG
# reader: Debian's python3 has no PIL here.
COVERAGE = """
import json, sys, numpy as np, open3d as o3d
r = {}
for k, p in json.loads(sys.argv[1]).items():
    a = np.asarray(o3d.io.read_image(p))
    if a.size == 0:
        r[k] = "unreadable"
        continue
    c = (a[..., :3].max(axis=-1) > 8).mean() if a.ndim == 3 else (a > 8).mean()
    r[k] = "%.1f%% (%dx%d)" % (100 * c, a.shape[1], a.shape[0]) + (" **blank**" if c < 0.01 else "")
print(json.dumps(r))
"""


def fmt(ms):
    return f"{ms:.1f}" if ms >= 10 else f"{ms:.2f}"


def spread(values):
    return f"{fmt(min(values))}-{fmt(max(values))}"


class Bench:
    def __init__(self, a):
        self.a = a
        self.tmp = tempfile.mkdtemp(prefix="shadelab_pybench_")
        self.images = a.images or os.path.join(self.tmp, "images")
        os.makedirs(self.images, exist_ok=True)
        env = dict(os.environ)
        # Python's default: the package's bytecode is cached (as pip install does) rather than
        # compiled again by every timed process.
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        extra = env.get("PYTHONPATH")
        env["PYTHONPATH"] = a.pythonpath + (":" + extra if extra else "")
        self.env_x = env  # with DISPLAY (the harness's Xvfb)
        self.env_nox = {k: v for k, v in env.items() if k != "DISPLAY"}
        self.py = a.python
        self.frame_cli = self.frame_python = None

    def run(self, cmd, env, check=True):
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, timeout=900)
        if check and p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-800:]}")
        return p

    def timed(self, cmd, env):
        """Wall time of one process in ms, from spawning it to its exit."""
        start = time.perf_counter()
        p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           text=True, timeout=900)
        ms = (time.perf_counter() - start) * 1e3
        if p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-800:]}")
        return ms

    def json_line(self, cmd, env):
        return json.loads(self.run(cmd, env).stdout.strip().splitlines()[-1])

    def cli_render(self, out):
        return [self.a.shadelab, "render", scene.BUNNY] + scene.cli_args() + ["-o", out]

    def jobs(self):
        """(key, label, command(out), env) of every whole-process job."""
        py, v = self.py, self.versions

        def job(name):
            return lambda out: [py, os.path.join(HERE, name), out]

        jobs = [
            ("shadelab-python", "Shadelab from Python: `import shadelab`, `load_mesh`, `render`, "
             "`save_image`", job("job_shadelab.py"), self.env_nox),
            ("shadelab-file", "Shadelab from Python, `render(..., output=)` (no NumPy): "
             "`import shadelab`, `load_mesh`, `render(mesh, output=out.png, ...)`",
             job("job_shadelab_file.py"), self.env_nox),
            ("shadelab-cli", "Shadelab's CLI: `shadelab render bunny.obj ... -o out.png`",
             self.cli_render, self.env_nox),
            ("moderngl", f"moderngl {v['moderngl']}, hand-written Phong shader, llvmpipe, "
             f"standalone {self.moderngl_label} context", job("job_moderngl.py"),
             self.env_moderngl),
            ("vtk", f"VTK {v['vtk']} offscreen under Xvfb, Phong interpolation",
             job("job_vtk.py"), self.env_x),
            ("open3d", f"Open3D {v['open3d']}, hidden Visualizer window under Xvfb, "
             "capture_screen_float_buffer", job("job_open3d.py"), self.env_x),
        ]
        return [j for j in jobs if self.python_ok or not j[0].startswith("shadelab-")
                or j[0] == "shadelab-cli"]

    def header(self):
        a = self.a
        checkout = os.path.dirname(os.path.abspath(a.shadelab))

        def git(*args):
            return subprocess.run(["git", "-C", checkout] + list(args), stdout=subprocess.PIPE,
                                  stderr=subprocess.DEVNULL, text=True).stdout.strip()

        self.commit = git("rev-parse", "HEAD") or "unknown"
        dirty = git("status", "--porcelain", "--untracked-files=no")
        with open("/proc/cpuinfo") as f:
            m = re.search(r"model name\s*:\s*(.*)", f.read())
        cpu = m.group(1).strip() if m else "unknown"
        self.versions = v = json.loads(self.run([self.py, "-c", VERSIONS], self.env_nox).stdout)
        self.python_ok = "shadelab_file" in v
        # moderngl: EGL without an X server if it starts, else GLX under the Xvfb.
        probe = self.run([self.py, "-c", EGL_PROBE], self.env_nox, check=False)
        if probe.returncode == 0:
            self.env_moderngl = dict(self.env_nox, SHADELAB_BENCH_MODERNGL_BACKEND="egl")
            self.moderngl_label, gl = "EGL (no X server)", probe.stdout.strip()
        else:
            self.env_moderngl = dict(self.env_x, SHADELAB_BENCH_MODERNGL_BACKEND="")
            error = (probe.stderr.strip().splitlines() or ["?"])[-1]
            self.moderngl_label, gl = f"GLX (under Xvfb; EGL failed: {error})", "?"
        uname = subprocess.run(["uname", "-a"], stdout=subprocess.PIPE, text=True).stdout.strip()
        print("# Python benchmark: Shadelab from Python against its CLI, VTK, Open3D and "
              "moderngl\n")
        print(f"Measured {time.strftime('%Y-%m-%d', time.gmtime())}, commit {self.commit[:7]}\n")
        print(f"- command: `bench/python/run.sh {a.repeats}`")
        print(f"- commit of the measured build's checkout: `{self.commit}`" +
              (" (with uncommitted changes)" if dirty else ""))
        print(f"- CLI: `{a.shadelab}`; Python package: "
              f"`{v.get('shadelab_file', 'not importable: ' + v.get('shadelab_error', ''))}`")
        print(f"- machine: `{uname}`")
        print(f"- CPU: {cpu}, {os.cpu_count()} hardware threads")
        print(f"- Python {v['python']} (`{self.py}`), NumPy {v['numpy']}, VTK {v['vtk']}, "
              f"Open3D {v['open3d']}, moderngl {v['moderngl']}; Mesa (moderngl's context): {gl}")
        print(f"- scene: `{scene.BUNNY}` at {scene.WIDTH}x{scene.HEIGHT}, Phong, back faces "
              f"culled, bench/ab.sh's camera, one point light: `shadelab render bunny.obj "
              f"{' '.join(scene.cli_args())}`")
        print(f"- load average at start: {loadavg()}")
        print()
        if not self.python_ok:
            print("**The shadelab Python package is not importable** "
                  f"({v.get('shadelab_error')}): its rows are missing.\n")

    def frame_section(self):
        a = self.a
        log("frames: shadelab bench against Renderer.render from Python")
        cli_cmd = ([a.shadelab, "bench", scene.BUNNY] + scene.cli_args() +
                   ["--frames", str(a.frames)])
        ppm = os.path.join(self.tmp, "cli.ppm")
        self.run(self.cli_render(ppm), self.env_nox)

        def py_cmd(mode):
            return [self.py, os.path.join(HERE, "frame_python.py"), "--frames", str(a.frames),
                    "--mode", mode, "--check-pixels", ppm]

        medians = {"cli": [], "mesh": [], "path": []}
        last = {}
        start_load = loadavg()
        for r in range(a.repeats):
            order = ["cli", "mesh", "path"]
            if r % 2:
                order.reverse()
            for side in order:
                if side == "cli":
                    res = self.json_line(cli_cmd, self.env_nox)
                else:
                    res = last[side] = self.json_line(py_cmd(side), self.env_nox)
                medians[side].append(res["median_ms"])
            log(f"  round {r + 1}/{a.repeats}: " +
                ", ".join(f"{k} {v[-1]:.3f}" for k, v in medians.items()))
        cli = self.frame_cli = scene.median(medians["cli"])
        target = cli * 1.05 + 0.2
        print("## 1. Frame: `Renderer.render` from Python against `shadelab bench`\n")
        print(f"- {a.repeats} rounds; each runs `shadelab bench --frames {a.frames}` (a C++ "
              "`Renderer` kept across frames, after one warm-up frame) and two Python processes "
              f"of {a.frames} frames after 3 warm-up frames, in turn (the order alternates); "
              "Python times `time.perf_counter()` around the call")
        print("- Python `mesh`: `Renderer().render(mesh, **options)` of a `Mesh` from `load_mesh` "
              "(the CLI bench too reads its mesh once); `path`: the bunny's path each frame (the "
              "Renderer keeps the mesh it read)")
        print(f"- options: `{scene.python_options()}`")
        print("- ms: the median over rounds of each process's median frame; range: of those "
              "medians; target: Python <= 1.05 x CLI + 0.2 ms")
        print(f"- load average at start: {start_load}\n")
        row("frame", "ms", "range ms", "Python / CLI", "Python - CLI ms", "target ms", "met")
        rule(7)
        row("`shadelab bench` (C++ `Renderer`)", f"{cli:.3f}",
            f"{min(medians['cli']):.3f}-{max(medians['cli']):.3f}", "-", "-", "-", "-")
        for side in ("mesh", "path"):
            m = scene.median(medians[side])
            if side == "mesh":
                self.frame_python = m
            row(f"`Renderer.render({side}, ...)` from Python", f"{m:.3f}",
                f"{min(medians[side]):.3f}-{max(medians[side]):.3f}", f"{m / cli:.3f}",
                f"{m - cli:+.3f}", f"<= {target:.3f}", "yes" if m <= target else "**no**")
        res = last["mesh"]
        chain = " -> ".join(f"`{c}`" for c in res["base_chain"])
        print("\nThe returned image (the last `mesh` process):\n")
        print(f"- `{res['image_type']}`, {res['dtype']} {tuple(res['shape'])}, writeable: "
              f"{res['writeable']}; base chain {chain}; an array on it owns the pixels (a copy): "
              f"{'**yes**' if res['an_array_owns_the_pixels'] else 'no'}")
        print(f"- `image = r.render(...)` 12 times in a loop (each image freed as the next "
              f"arrives): {res['distinct_addresses']} distinct pixel addresses, the last four "
              f"frames in {res['address_cycle']}; 6 images kept alive at once: "
              f"{res['kept_images_distinct_addresses']} addresses, "
              f"{res['kept_images_median_ms']:.3f} ms a frame (fresh buffers)")
        print("- the same pixels as the CLI's image of the same flags (a binary PPM): " +
              ("yes" if res.get("same_pixels_as_cli") else "**no**"))
        print(f"\nLoad average at the end: {loadavg()}\n")

    def whole_process_section(self):
        a = self.a
        jobs = self.jobs()
        log("whole process: first runs (images, warm-up)")
        images = {}
        for key, _, cmd, env in jobs:
            images[key] = os.path.join(self.images, f"{key}.png")
            self.timed(cmd(images[key]), env)
        # Python's own start, and with NumPy: what every Python job pays before it draws.
        scale = [("python", "`python3 -c pass`", [self.py, "-c", "pass"]),
                 ("numpy", "`python3 -c 'import numpy'`", [self.py, "-c", "import numpy"])]
        times = {k: [] for k in [j[0] for j in jobs] + [s[0] for s in scale]}
        start_load = loadavg()
        for r in range(a.repeats):
            shift = r % len(jobs)
            for key, _, cmd, env in jobs[shift:] + jobs[:shift]:
                times[key].append(self.timed(cmd(os.path.join(self.tmp, f"{key}.png")), env))
            for key, _, cmd in scale:
                times[key].append(self.timed(cmd, self.env_nox))
            log(f"  round {r + 1}/{a.repeats}: " +
                ", ".join(f"{k} {v[-1]:.0f}" for k, v in times.items()))
        end_load = loadavg()
        # Frame times in-process where measurable (Shadelab's come from section 1).
        frames = {"shadelab-cli": self.frame_cli, "shadelab-python": self.frame_python}
        for key, _, cmd, env in jobs:
            if key.startswith("shadelab"):
                continue
            meds = [self.json_line(cmd(os.path.join(self.tmp, f"{key}-f.png")) +
                                   ["--frames", str(a.competitor_frames), "--warmup", "3"],
                                   env)["median_ms"] for _ in range(a.competitor_rounds)]
            frames[key] = scene.median(meds)
            log(f"  frames {key}: {meds}")
        # Where the Python job's time goes: its steps timed inside the process.
        phases, file_phases = {}, {}
        if self.python_ok:
            for _ in range(a.repeats):
                for name, into in (("job_shadelab.py", phases),
                                   ("job_shadelab_file.py", file_phases)):
                    res = self.json_line([self.py, os.path.join(HERE, name),
                                          os.path.join(self.tmp, "phases.png"), "--phases"],
                                         self.env_nox)
                    for k, v in res.items():
                        into.setdefault(k, []).append(v)
        # Open3D's renderer meant for headless use: does it start?
        off = self.run([self.py, os.path.join(HERE, "job_open3d_offscreen.py"),
                        os.path.join(self.images, "open3d-offscreen.png")], self.env_nox,
                       check=False)
        off_lines = [l for l in re.sub(r"\x1b\[[0-9;]*m", "", off.stderr).splitlines() if l.strip()]
        coverage = self.coverage(images)

        print("## 2. Whole process: import, read the bunny, render, save a PNG\n")
        print(f"- {a.repeats} runs of each process after one untimed run, the order rotating "
              "each round; wall time around the harness's `subprocess.run`; VTK and Open3D draw "
              "to one Xvfb that run.sh started before (its start is not timed)")
        print(f"- frame ms: in-process, the median over {a.competitor_rounds} processes of each "
              f"one's median of {a.competitor_frames} frames after 3 warm-up frames, drawing and "
              "reading the pixels back into memory (Shadelab's are section 1's)")
        print("- Python's bytecode cache on (PYTHONDONTWRITEBYTECODE is removed from the jobs' "
              "environment), as after `pip install`; the untimed first run writes it")
        print("- target: issue 21's whole process under 150 ms, for both Shadelab-from-Python "
              "rows: the NumPy one (render returns an array, save_image writes it) is the figure "
              "for array users, the `output=` one for batch jobs that only write files")
        print("- coverage: the share of the saved image's pixels that are not black (the "
              "background); under 1% is marked blank (a failed render)")
        print(f"- load average at start: {start_load}\n")
        row("process", "median ms", "min-max ms", "/ Shadelab Python", "frame ms", "coverage",
            "target", "met")
        rule(8)
        ref = scene.median(times["shadelab-python"]) if self.python_ok else None
        for key, label, _, _ in jobs:
            m = scene.median(times[key])
            target = met = "-"
            if key in ("shadelab-python", "shadelab-file"):
                target, met = "< 150 ms", "yes" if m < 150 else "**no**"
            row(label, fmt(m), spread(times[key]), f"{m / ref:.1f}x" if ref else "-",
                fmt(frames[key]) if frames.get(key) else "-", coverage.get(key, "?"), target, met)
        for key, label, _ in scale:
            m = scene.median(times[key])
            row(f"{label} (for scale)", fmt(m), spread(times[key]),
                f"{m / ref:.2f}x" if ref else "-", "-", "-", "-", "-")
        print()
        if phases:
            steps = ", ".join(f"{k} {fmt(scene.median(v))}" for k, v in phases.items())
            rest = scene.median(times["shadelab-python"]) - sum(
                scene.median(v) for v in phases.values())
            print(f"The Python job's steps, timed inside it (medians of {a.repeats} more runs, "
                  f"ms): {steps}; the interpreter's start and exit, the rest: about {fmt(rest)}. "
                  f"Shadelab's job less `import numpy`'s process: "
                  f"{fmt(ref - scene.median(times['numpy']))} ms.\n")
        if file_phases:
            steps = ", ".join(f"{k} {fmt(scene.median(v))}" for k, v in file_phases.items())
            rest = scene.median(times["shadelab-file"]) - sum(
                scene.median(v) for v in file_phases.values())
            print(f"The `output=` job's steps (medians of {a.repeats} more runs, ms): {steps}; "
                  f"the interpreter's start and exit, the rest: about {fmt(rest)}. It imports no "
                  "NumPy (the job exits with an error if `numpy` is in `sys.modules`).\n")
        if off.returncode:
            print(f"Open3D's OffscreenRenderer without an X server does not start (exit status "
                  f"{off.returncode}): `{off_lines[-1] if off_lines else '?'}`\n")
        else:
            print("Open3D's OffscreenRenderer started without an X server (not timed).\n")
        if self.python_ok:
            with open(images["shadelab-python"], "rb") as f1:
                with open(images["shadelab-cli"], "rb") as f2:
                    same = f1.read() == f2.read()
            print(f"The Python job's PNG and the CLI's are "
                  f"{'the same bytes' if same else '**different bytes**'}.\n")
            with open(images["shadelab-file"], "rb") as f1:
                with open(images["shadelab-cli"], "rb") as f2:
                    same = f1.read() == f2.read()
            print(f"The `output=` job's PNG and the CLI's are "
                  f"{'the same bytes' if same else '**different bytes**'}.\n")
        print("What each draws: moderngl the same equation and coefficients as Shadelab; VTK "
              "Shadelab's coefficients with VTK's other defaults (8 samples of multisampling "
              "among them); Open3D its own lights, grey material and shading (its legacy "
              "Visualizer cannot set them). moderngl's job reads the OBJ and computes normals "
              "with NumPy and writes its PNG with zlib (no PIL here).\n")
        print(f"Load average at the end of the timed runs: {end_load}; after the frames: "
              f"{loadavg()}\n")

    def coverage(self, files):
        p = self.run([self.py, "-c", COVERAGE, json.dumps(files)], self.env_nox, check=False)
        try:
            return json.loads(p.stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            return {}

    def memory_section(self):
        a = self.a
        log(f"memory: {a.memory_frames} frames")
        start_load = loadavg()
        p = self.run([self.py, os.path.join(HERE, "memory_python.py"),
                      "--frames", str(a.memory_frames), "--warmup", "20"], self.env_nox)
        print(f"## 3. Memory: {a.memory_frames} frames in a loop from Python\n")
        print("- one process; each loop runs 20 warm-up frames, then the frames; the resident "
              "size (`/proc/self/statm`) before, every tenth of the loop, and after (after "
              "`gc.collect()`), and its peak (`ru_maxrss`); each image is dropped as the next "
              "comes")
        print("- target: nothing measurable; met = the live heap grew by under 64 KiB (64 bytes "
              "a frame) and the resident size by under 1 MiB over the loop. "
              "`shadelab.render()` takes fresh buffers each call, whose pages the allocator "
              "keeps or returns as it likes, so its resident size moves in steps that the live "
              f"heap does not; one frame's image is {scene.WIDTH * scene.HEIGHT * 3 // 1024} KiB")
        print("- live heap: the bytes malloc has handed out and not had back, over all of "
              "glibc's arenas (`malloc_info`), after the loop less before: a leak in C++ shows "
              "there even when the resident size hides it or a freed-but-kept page inflates it")
        print(f"- load average at start: {start_load}\n")
        row("loop", "frames", "s", "RSS before KiB", "growth KiB", "second half KiB",
            "growth at each tenth KiB", "peak growth KiB", "live heap growth bytes",
            "Python objects", "met")
        rule(11)
        for r in (json.loads(line) for line in p.stdout.strip().splitlines()):
            live = r["live_heap_growth_bytes"]
            met = ("yes" if r["rss_growth_kib"] < 1024 and (live is None or live < 64 * 1024)
                   else "**no**")
            row(f"`{r['way']}`", r["frames"], r["seconds"], r["rss_before_kib"],
                f"{r['rss_growth_kib']:+d}", f"{r['second_half_growth_kib']:+d}",
                " ".join(str(x) for x in r["rss_samples_kib"]), f"{r['maxrss_growth_kib']:+d}",
                "-" if r["live_heap_growth_bytes"] is None else f"{r['live_heap_growth_bytes']:+d}",
                f"{r['gc_objects_growth']:+d}", met)
        print(f"\nLoad average at the end: {loadavg()}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--shadelab", required=True, help="the shadelab CLI")
    p.add_argument("--pythonpath", required=True, help="the folder holding the shadelab package")
    p.add_argument("--python", default="/usr/bin/python3")
    p.add_argument("--repeats", type=int, default=7, help="rounds of sections 1 and 2")
    p.add_argument("--frames", type=int, default=30, help="frames a process, section 1")
    p.add_argument("--competitor-frames", type=int, default=10)
    p.add_argument("--competitor-rounds", type=int, default=3)
    p.add_argument("--memory-frames", type=int, default=1000)
    p.add_argument("--images", help="keep every side's image in this folder")
    p.add_argument("--sections", default="frame,whole,memory")
    p.add_argument("--xvfb-pid", type=int, default=0, help="counted as the benchmark's own CPU")
    a = p.parse_args()
    b = Bench(a)
    t0, busy0, x0 = time.time(), busy_ticks(), process_ticks(a.xvfb_pid)
    self0 = resource.getrusage(resource.RUSAGE_SELF)
    children0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    b.header()
    sections = a.sections.split(",")
    if "frame" in sections and b.python_ok:
        b.frame_section()
    if "whole" in sections:
        b.whole_process_section()
    if "memory" in sections and b.python_ok:
        b.memory_section()
    hz = os.sysconf("SC_CLK_TCK")
    self1 = resource.getrusage(resource.RUSAGE_SELF)
    children1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    own = sum(getattr(after, f) - getattr(before, f)
              for before, after in ((self0, self1), (children0, children1))
              for f in ("ru_utime", "ru_stime")) + (process_ticks(a.xvfb_pid) - x0) / hz
    wall = time.time() - t0
    other = max(0.0, (busy_ticks() - busy0) / hz - own)
    print(f"Other processes' CPU time during the run: {other:.1f} CPU-seconds, "
          f"{100 * other / (wall * os.cpu_count()):.0f}% of the machine during the {wall:.0f} s "
          "run (0% = a quiet machine).")
    if a.images:
        log(f"images kept in {a.images}")
    shutil.rmtree(b.tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
