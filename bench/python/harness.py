"""Runs the Python benchmark of issue 21 and prints its Markdown results on standard output
(progress on standard error). Started by run.sh, which finds the binaries, installs missing
competitors and starts the one Xvfb the X-only competitors draw to (DISPLAY).

Every measurement is a ratio against other software in the same run: rounds alternate the sides,
so that a drift of the shared machine's speed falls on all of them alike, and figures are
medians over repeats."""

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
import scene  # noqa: E402


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def fmt(ms):
    return f"{ms:.1f}" if ms >= 10 else f"{ms:.2f}"


def busy_ticks():
    with open("/proc/stat") as f:
        cpu = f.readline().split()
    return sum(int(cpu[i]) for i in (1, 2, 3, 6, 7, 8))


def process_ticks(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return int(fields[11]) + int(fields[12])
    except (OSError, ValueError, IndexError):
        return 0


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


class Bench:
    def __init__(self, a):
        self.a = a
        self.tmp = tempfile.mkdtemp(prefix="shadelab_pybench_")
        self.images = a.images or os.path.join(self.tmp, "images")
        os.makedirs(self.images, exist_ok=True)
        env = dict(os.environ)
        env["PYTHONPATH"] = a.pythonpath + (":" + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        self.env_x = env  # with DISPLAY (the harness's Xvfb)
        self.env_nox = {k: v for k, v in env.items() if k != "DISPLAY"}
        self.py = a.python

    # --- helpers -------------------------------------------------------------------------------
    def run(self, cmd, env, check=True, timeout=600):
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, timeout=timeout)
        if check and p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-800:]}")
        return p

    def timed(self, cmd, env):
        start = time.perf_counter()
        p = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           text=True, timeout=600)
        ms = (time.perf_counter() - start) * 1e3
        if p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-800:]}")
        return ms

    def json_line(self, cmd, env):
        out = self.run(cmd, env).stdout.strip().splitlines()
        return json.loads(out[-1])

    # --- the sides -----------------------------------------------------------------------------
    def cli_render(self, out):
        return [self.a.shadelab, "render", scene.BUNNY] + scene.cli_args() + ["-o", out]

    def jobs(self):
        """(key, label, command(out), env) of every whole-process job."""
        py, j = self.py, lambda name: os.path.join(HERE, name)
        return [
            ("shadelab-python", "Shadelab from Python: `import shadelab`, `load_mesh`, `render`, `save_image`",
             lambda out: [py, j("job_shadelab.py"), out], self.env_nox),
            ("shadelab-cli", "Shadelab's CLI: `shadelab render bunny.obj ... -o out.png`",
             self.cli_render, self.env_nox),
            ("moderngl", f"moderngl {self.versions.get('moderngl', '?')}, hand-written Phong shader, "
                         f"llvmpipe, standalone {self.moderngl_backend_label} context",
             lambda out: [py, j("job_moderngl.py"), out], self.env_moderngl),
            ("vtk", f"VTK {self.versions.get('vtk', '?')} offscreen under Xvfb, Phong interpolation",
             lambda out: [py, j("job_vtk.py"), out], self.env_x),
            ("open3d", f"Open3D {self.versions.get('open3d', '?')}, hidden Visualizer window under Xvfb, "
                       "capture_screen_float_buffer",
             lambda out: [py, j("job_open3d.py"), out], self.env_x),
        ]

    # --- sections ------------------------------------------------------------------------------
    def header(self):
        a = self.a
        checkout = os.path.dirname(os.path.abspath(a.shadelab))
        git = lambda *args: subprocess.run(["git", "-C", checkout] + list(args), stdout=subprocess.PIPE,
                                           stderr=subprocess.DEVNULL, text=True).stdout.strip()
        commit = git("rev-parse", "HEAD") or "unknown"
        dirty = git("status", "--porcelain", "--untracked-files=no")
        self.commit = commit
        cpu = "unknown"
        with open("/proc/cpuinfo") as f:
            m = re.search(r"model name\s*:\s*(.*)", f.read())
            cpu = m.group(1).strip() if m else cpu
        v = self.run([self.py, "-c", """
import json, sys, numpy, moderngl
r = {"python": sys.version.split()[0], "numpy": numpy.__version__, "moderngl": moderngl.__version__}
try:
    import open3d; r["open3d"] = open3d.__version__
except Exception as e: r["open3d"] = "not importable: %s" % e
try:
    import vtkmodules.vtkCommonCore as c; r["vtk"] = c.vtkVersion.GetVTKVersion()
except Exception as e: r["vtk"] = "not importable: %s" % e
try:
    import shadelab; r["shadelab"] = getattr(shadelab, "__version__", "?"); r["shadelab_file"] = shadelab.__file__
except Exception as e: r["shadelab"] = "not importable: %s" % e
print(json.dumps(r))"""], self.env_nox).stdout
        self.versions = json.loads(v)
        # moderngl: EGL without an X server if it starts, else GLX under the Xvfb.
        probe = self.run([self.py, "-c", "import moderngl; c = moderngl.create_standalone_context("
                          "require=330, backend='egl'); print(c.info['GL_RENDERER'] + ' | ' + "
                          "c.info['GL_VERSION'])"], self.env_nox, check=False)
        if probe.returncode == 0:
            self.env_moderngl = dict(self.env_nox, SHADELAB_BENCH_MODERNGL_BACKEND="egl")
            self.moderngl_backend_label = "EGL (no X server)"
            self.gl = probe.stdout.strip()
        else:
            self.env_moderngl = dict(self.env_x, SHADELAB_BENCH_MODERNGL_BACKEND="")
            self.moderngl_backend_label = "GLX (under Xvfb; EGL failed: %s)" % probe.stderr.strip().splitlines()[-1]
            self.gl = "?"
        py_ok = not self.versions["shadelab"].startswith("not importable")
        self.python_ok = py_ok
        print(f"# Python benchmark: Shadelab from Python against its CLI, VTK, Open3D and moderngl\n")
        print(f"Measured {time.strftime('%Y-%m-%d', time.gmtime())}, commit {commit[:7]}\n")
        print(f"- command: `bench/python/run.sh {a.repeats}` (frames per process: {a.frames})")
        print(f"- commit of the measured build's checkout: `{commit}`" + (" (with uncommitted changes)" if dirty else ""))
        print(f"- CLI: `{a.shadelab}`; Python package: `{self.versions.get('shadelab_file', self.versions['shadelab'])}`")
        uname = subprocess.run(["uname", "-a"], stdout=subprocess.PIPE, text=True).stdout.strip()
        print(f"- machine: `{uname}`")
        print(f"- CPU: {cpu}, {os.cpu_count()} hardware threads")
        print(f"- Python {self.versions['python']} (`{self.py}`), NumPy {self.versions['numpy']}, "
              f"VTK {self.versions['vtk']}, Open3D {self.versions['open3d']}, moderngl {self.versions['moderngl']}")
        print(f"- Mesa (moderngl's context): {self.gl}")
        print(f"- scene: {scene.BUNNY} at {scene.WIDTH}x{scene.HEIGHT}, Phong, back faces culled, "
              f"bench/ab.sh's camera, one point light; flags `{' '.join(scene.cli_args())}`")
        print(f"- load average at start: {loadavg()}")
        print()
        if not py_ok:
            print(f"**The shadelab Python package is not importable** ({self.versions['shadelab']}): "
                  "its rows are missing.\n")

    def frame_section(self):
        a = self.a
        log("frames: shadelab bench against Renderer.render from Python")
        cli_cmd = [a.shadelab, "bench", scene.BUNNY] + scene.cli_args() + ["--frames", str(a.frames)]
        ppm = os.path.join(self.tmp, "cli.ppm")
        self.run(self.cli_render(ppm), self.env_nox)
        py_cmd = lambda mode: [self.py, os.path.join(HERE, "frame_python.py"), "--frames", str(a.frames),
                               "--mode", mode, "--check-pixels", ppm]
        sides = {"cli": [], "mesh": [], "path": []}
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
                    res = self.json_line(py_cmd(side), self.env_nox)
                    last[side] = res
                sides[side].append(res["median_ms"])
            log(f"  round {r + 1}/{a.repeats}: " + ", ".join(f"{k} {v[-1]:.3f}" for k, v in sides.items()))
        cli = scene.median(sides["cli"])
        self.frame_cli = cli
        print("## 1. Frame: `Renderer.render` from Python against `shadelab bench`\n")
        print(f"- {a.repeats} rounds; each round runs `shadelab bench` (its C++ `Renderer` kept across "
              f"frames, one warm-up frame) and two Python processes, in turn (the order alternates); each "
              f"process times {a.frames} frames, the Python ones after 3 warm-up frames, by "
              "`time.perf_counter()` around the call")
        print("- Python `mesh`: `Renderer().render(mesh, **options)` of a `Mesh` from `load_mesh` (as the "
              "CLI bench loads its mesh once); `path`: the bunny's path each frame (the Renderer keeps "
              "the mesh it read)")
        print(f"- options: `{scene.python_options()}`")
        print(f"- the figures are the median over rounds of each process's median frame (range of those "
              f"medians); target: Python <= 1.05 x CLI + 0.2 ms")
        print(f"- load average at start: {start_load}\n")
        print("| frame | ms | range ms | Python / CLI | Python - CLI ms | target ms | met |")
        print("|---|---|---|---|---|---|---|")
        print(f"| `shadelab bench` (C++ `Renderer`) | {cli:.3f} | {min(sides['cli']):.3f}-{max(sides['cli']):.3f} | - | - | - | - |")
        target = cli * 1.05 + 0.2
        self.frame_python = None
        for side, label in (("mesh", "`Renderer.render(mesh, ...)` from Python"),
                            ("path", "`Renderer.render(path, ...)` from Python")):
            m = scene.median(sides[side])
            if side == "mesh":
                self.frame_python = m
            print(f"| {label} | {m:.3f} | {min(sides[side]):.3f}-{max(sides[side]):.3f} | {m / cli:.3f} | "
                  f"{m - cli:+.3f} | <= {target:.3f} | {'yes' if m <= target else 'no'} |")
        print()
        res = last["mesh"]
        copies = res["an_array_owns_the_pixels"]
        print("The returned image (from the last `mesh` process):\n")
        print(f"- type `{res['image_type']}`, {res['dtype']} {tuple(res['shape'])}, writeable: {res['writeable']}; "
              f"base chain: {' -> '.join('`%s`' % c for c in res['base_chain'])}; an array on it owns "
              f"the pixels (a copy): {'**yes**' if copies else 'no'}")
        print(f"- `image = r.render(...)` 12 times in a loop (the previous image freed as the next "
              f"arrives): {res['distinct_addresses']} distinct pixel addresses, the last four frames "
              f"in {res['address_cycle']}; 6 images kept alive at once: "
              f"{res['kept_images_distinct_addresses']} addresses, {res['kept_images_median_ms']:.3f} ms a frame")
        print(f"- same pixels as the CLI's image of the same flags (binary PPM): "
              f"{'yes' if res.get('same_pixels_as_cli') else '**no**'}")
        print(f"\nLoad average at the end: {loadavg()}\n")

    def whole_process_section(self):
        a = self.a
        jobs = [j for j in self.jobs() if self.python_ok or j[0] != "shadelab-python"]
        log("whole process: first runs (images, warm-up)")
        coverage_files = {}
        for key, label, cmd, env in jobs:
            out = os.path.join(self.images, f"{key}.png")
            self.timed(cmd(out), env)
            coverage_files[key] = out
        times = {j[0]: [] for j in jobs}
        start_load = loadavg()
        # Python's own start, and with NumPy: what every Python job pays before it draws.
        base_jobs = [("python", "`python3 -c pass`", [self.py, "-c", "pass"]),
                     ("numpy", "`python3 -c 'import numpy'`", [self.py, "-c", "import numpy"])]
        for k, _, _ in base_jobs:
            times[k] = []
        for r in range(a.repeats):
            order = list(range(len(jobs)))
            order = order[r % len(order):] + order[:r % len(order)]
            for i in order:
                key, label, cmd, env = jobs[i]
                times[key].append(self.timed(cmd(os.path.join(self.tmp, f"{key}.png")), env))
            for k, _, cmd in base_jobs:
                times[k].append(self.timed(cmd, self.env_nox))
            log(f"  round {r + 1}/{a.repeats}: " + ", ".join(f"{k} {v[-1]:.0f}" for k, v in times.items()))
        # Frame times in-process where measurable (the Shadelab ones come from section 1).
        frames = {}
        for key, label, cmd, env in jobs:
            if key.startswith("shadelab"):
                continue
            meds = []
            for _ in range(a.competitor_rounds):
                res = self.json_line(cmd(os.path.join(self.tmp, f"{key}-f.png")) +
                                     ["--frames", str(a.competitor_frames), "--warmup", "3"], env)
                meds.append(res["median_ms"])
            frames[key] = meds
            log(f"  frames {key}: {meds}")
        frames["shadelab-cli"] = [self.frame_cli] if getattr(self, "frame_cli", None) else []
        frames["shadelab-python"] = [self.frame_python] if getattr(self, "frame_python", None) else []
        # Open3D's headless renderer: does it start?
        off = self.run([self.py, os.path.join(HERE, "job_open3d_offscreen.py"),
                        os.path.join(self.images, "open3d-offscreen.png")], self.env_nox, check=False)
        off_msg = re.sub(r"\x1b\[[0-9;]*m", "", off.stderr).strip().splitlines()
        off_msg = [l for l in off_msg if l.strip()]
        coverage = self.coverage(coverage_files)

        print("## 2. Whole process: import, load the bunny, render, save a PNG\n")
        print(f"- {a.repeats} runs of each process after one untimed run (the order rotates each round); wall "
              "time from the harness's `subprocess.run`; the X-only ones draw to one Xvfb started "
              "once by run.sh (its start is not timed)")
        print(f"- frame: in-process, the median over {a.competitor_rounds} processes of each one's median of "
              f"{a.competitor_frames} frames after 3 warm-up frames, drawing and reading the pixels back "
              "into memory (Shadelab's from section 1)")
        print("- coverage: the share of the saved image's pixels not left black (the background); "
              "under 1% is marked blank (a failed render)")
        print(f"- load average at start: {start_load}\n")
        print("| process | median ms | min-max ms | / Shadelab Python | frame ms | coverage | target | met |")
        print("|---|---|---|---|---|---|---|---|")
        ref = scene.median(times["shadelab-python"]) if "shadelab-python" in times else None
        for key, label, cmd, env in jobs:
            t = times[key]
            m = scene.median(t)
            f = scene.median(frames[key]) if frames.get(key) else None
            target = met = "-"
            if key == "shadelab-python":
                target, met = "< 150 ms", "yes" if m < 150 else "no"
            print(f"| {label} | {fmt(m)} | {fmt(min(t))}-{fmt(max(t))} | "
                  f"{m / ref:.1f}x | {fmt(f) if f else '-'} | {coverage.get(key, '?')} | {target} | {met} |"
                  if ref else
                  f"| {label} | {fmt(m)} | {fmt(min(t))}-{fmt(max(t))} | - | {fmt(f) if f else '-'} | "
                  f"{coverage.get(key, '?')} | {target} | {met} |")
        for k, label, _ in base_jobs:
            t = times[k]
            print(f"| {label} (for scale) | {fmt(scene.median(t))} | {fmt(min(t))}-{fmt(max(t))} | "
                  f"{scene.median(t) / ref:.2f}x | - | - | - | - |" if ref else
                  f"| {label} (for scale) | {fmt(scene.median(t))} | {fmt(min(t))}-{fmt(max(t))} | - | - | - | - | - |")
        print()
        status = "started" if off.returncode == 0 else f"does not start (exit status {off.returncode})"
        print(f"Open3D's OffscreenRenderer without an X server {status}" +
              (f": `{off_msg[-1]}`" if off.returncode and off_msg else "") + "\n")
        if "shadelab-python" in coverage_files and "shadelab-cli" in coverage_files:
            same = open(coverage_files["shadelab-python"], "rb").read() == open(coverage_files["shadelab-cli"], "rb").read()
            print(f"The Python job's PNG and the CLI's are {'the same bytes' if same else '**different bytes**'}.\n")
        print("What each competitor draws: VTK with its defaults otherwise (8 samples of multisampling), "
              "Open3D with its own lights, grey material and shading (not settable in its legacy Visualizer), "
              "moderngl with the same equation and coefficients as Shadelab. moderngl's job parses the "
              "OBJ and computes normals with NumPy and writes its PNG with zlib (there is no PIL here).\n")
        print(f"Load average at the end: {loadavg()}\n")

    def coverage(self, files):
        """Share of non-black pixels of each PNG, read with Open3D's PNG reader (no PIL here)."""
        code = ("import json, sys, numpy as np, open3d as o3d\n"
                "r = {}\n"
                "for k, p in json.loads(sys.argv[1]).items():\n"
                "    a = np.asarray(o3d.io.read_image(p))\n"
                "    if a.size == 0: r[k] = 'unreadable'; continue\n"
                "    c = (a[..., :3].max(axis=-1) > 8).mean() if a.ndim == 3 else (a > 8).mean()\n"
                "    r[k] = '%.1f%% (%dx%d)' % (100 * c, a.shape[1], a.shape[0]) + (' **blank**' if c < 0.01 else '')\n"
                "print(json.dumps(r))\n")
        p = self.run([self.py, "-c", code, json.dumps(files)], self.env_nox, check=False)
        try:
            return json.loads(p.stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            return {}

    def memory_section(self):
        a = self.a
        log(f"memory: {a.memory_frames} frames")
        start_load = loadavg()
        p = self.run([self.py, os.path.join(HERE, "memory_python.py"), "--frames", str(a.memory_frames),
                      "--warmup", "20"], self.env_nox)
        rows = [json.loads(l) for l in p.stdout.strip().splitlines()]
        print(f"## 3. Memory: {a.memory_frames} frames in a loop from Python\n")
        print("- one process; each way runs 20 warm-up frames, then the loop; resident memory from "
              "`/proc/self/statm` and the peak (`ru_maxrss`) before and after the loop, after "
              "`gc.collect()`; the images are dropped as they come")
        print("- target: nothing measurable; met = the resident size and its peak each grew by under "
              "1 MiB over the loop (a leak of 1 KiB a frame would show); one frame's image is "
              f"{scene.WIDTH * scene.HEIGHT * 3 // 1024} KiB")
        print(f"- load average at start: {start_load}\n")
        print("| loop | frames | s | RSS before KiB | RSS after KiB | growth KiB | growth bytes a frame | peak growth KiB | Python objects growth | met |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            met = r["rss_growth_kib"] < 1024 and r["maxrss_growth_kib"] < 1024
            print(f"| `{r['way']}` | {r['frames']} | {r['seconds']} | {r['rss_before_kib']} | {r['rss_after_kib']} | "
                  f"{r['rss_growth_kib']:+d} | {r['rss_growth_kib'] * 1024 / r['frames']:+.0f} | {r['maxrss_growth_kib']:+d} | {r['gc_objects_growth']:+d} | "
                  f"{'yes' if met else 'no'} |")
        print(f"\nLoad average at the end: {loadavg()}\n")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--shadelab", required=True, help="the shadelab CLI")
    p.add_argument("--pythonpath", required=True, help="the folder holding the shadelab package")
    p.add_argument("--python", default="/usr/bin/python3")
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--competitor-frames", type=int, default=10)
    p.add_argument("--competitor-rounds", type=int, default=3)
    p.add_argument("--memory-frames", type=int, default=1000)
    p.add_argument("--images", help="keep every side's image in this folder")
    p.add_argument("--sections", default="frame,whole,memory")
    p.add_argument("--xvfb-pid", type=int, default=0, help="counted as the benchmark's own CPU")
    a = p.parse_args()
    b = Bench(a)
    t0, busy0, x0 = time.time(), busy_ticks(), process_ticks(a.xvfb_pid)
    own0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    b.header()
    sections = a.sections.split(",")
    if "frame" in sections and b.python_ok:
        b.frame_section()
    if "whole" in sections:
        b.whole_process_section()
    if "memory" in sections and b.python_ok:
        b.memory_section()
    own1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    hz = os.sysconf("SC_CLK_TCK")
    busy = (busy_ticks() - busy0) / hz
    own = (own1.ru_utime + own1.ru_stime - own0.ru_utime - own0.ru_stime +
           (process_ticks(a.xvfb_pid) - x0) / hz)
    ru = resource.getrusage(resource.RUSAGE_SELF)
    own += ru.ru_utime + ru.ru_stime
    wall = time.time() - t0
    other = max(0.0, busy - own)
    print(f"Other processes' CPU time during the run: {other:.1f} CPU-seconds, "
          f"{100 * other / (wall * os.cpu_count()):.0f}% of the machine during the {wall:.0f} s run "
          "(0% = a quiet machine).")
    if a.images:
        log(f"images kept in {a.images}")
    else:
        shutil.rmtree(b.tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
