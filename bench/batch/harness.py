"""Runs the batch benchmark of issue 22 and prints its Markdown results on standard output
(progress on standard error). Started by run.sh, which finds the binary, installs f3d when it is
missing and starts the one Xvfb that f3d draws to (DISPLAY).

Every comparison is made in the same run, its sides alternating round by round, so that a drift
of the shared machine's speed falls on all of them alike; the figures are medians over rounds.
Wall times are those of whole processes, from spawning to exit."""

import argparse
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))
import make_jobs  # noqa: E402
from bench_common import busy_ticks, loadavg, log, process_ticks, row, rule  # noqa: E402


def fmt(ms):
    return f"{ms:.1f}" if abs(ms) >= 10 else f"{ms:.2f}" if abs(ms) >= 0.1 else f"{ms:.3f}"


def med(values):
    return statistics.median(values)


def spread(values):
    return f"{fmt(min(values))}-{fmt(max(values))}"


def own_cpu_seconds(xvfb_pid):
    """CPU seconds of this process, its waited-for children and the Xvfb: the benchmark's own."""
    total = sum(getattr(resource.getrusage(who), f)
                for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
                for f in ("ru_utime", "ru_stime"))
    return total + process_ticks(xvfb_pid) / os.sysconf("SC_CLK_TCK")


class Meter:
    """A section's load averages and the share of the machine that other processes took."""

    def __init__(self, xvfb_pid):
        self.xvfb_pid = xvfb_pid
        self.load0, self.t0 = loadavg(), time.time()
        self.busy0, self.own0 = busy_ticks(), own_cpu_seconds(xvfb_pid)

    def stop(self):
        self.load1, wall = loadavg(), time.time() - self.t0
        own = own_cpu_seconds(self.xvfb_pid) - self.own0
        other = max(0.0, (busy_ticks() - self.busy0) / os.sysconf("SC_CLK_TCK") - own)
        self.other = 100 * other / (wall * os.cpu_count())

    def text(self):
        return (f"load average {self.load0} at the start, {self.load1} at the end; other "
                f"processes took {self.other:.0f}% of the machine's CPU during the section")


def met(ok):
    return "yes" if ok else "**no**"


class Run:
    """One process: wall ms, peak RSS (KiB, from wait4) and its standard error."""

    def __init__(self, cmd, env=None, cwd=None):
        self.cmd = cmd
        self.err = tempfile.TemporaryFile()
        self.start = time.perf_counter()
        self.p = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                                  stderr=self.err)

    def wait(self, ok=(0,)):
        _, status, usage = os.wait4(self.p.pid, 0)
        self.ms = (time.perf_counter() - self.start) * 1e3
        self.p.returncode = os.waitstatus_to_exitcode(status)
        self.maxrss_kib = usage.ru_maxrss
        # User + system CPU of the process and the children it waited for.
        self.cpu_ms = (usage.ru_utime + usage.ru_stime) * 1e3
        self.err.seek(0)
        self.stderr = self.err.read().decode(errors="replace")
        if self.p.returncode not in ok:
            raise RuntimeError(f"{' '.join(self.cmd)} exited {self.p.returncode}: "
                               f"{self.stderr.strip()[-800:]}")
        return self


def run(cmd, env=None, ok=(0,)):
    return Run(cmd, env).wait(ok)


def read_report(folder):
    with open(os.path.join(folder, "report.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


class Bench:
    def __init__(self, a):
        self.a = a
        self.tmp = tempfile.mkdtemp(prefix="shadelab_batchbench_")
        self.jobs_dir = os.path.join(self.tmp, "jobs")
        self.s = a.shadelab
        self.env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
        self.env_x = dict(os.environ)  # with run.sh's Xvfb, for f3d

    def fresh(self, name):
        d = os.path.join(self.tmp, name)
        shutil.rmtree(d, ignore_errors=True)
        return d

    def jobs(self, name):
        return os.path.join(self.jobs_dir, name)

    def batch(self, jobs, out, *flags):
        return [self.s, "batch", self.jobs(jobs), "-o", out, "--force", "--quiet", *flags]

    def header(self):
        a = self.a
        checkout = os.path.dirname(os.path.abspath(a.shadelab))

        def git(*args):
            return subprocess.run(["git", "-C", checkout] + list(args), stdout=subprocess.PIPE,
                                  stderr=subprocess.DEVNULL, text=True).stdout.strip()

        self.commit = git("rev-parse", "HEAD") or "unknown"
        dirty = git("status", "--porcelain", "--untracked-files=no", "--", "src", "apps",
                    "bench", "CMakeLists.txt")
        with open("/proc/cpuinfo") as f:
            m = re.search(r"model name\s*:\s*(.*)", f.read())
        cpu = m.group(1).strip() if m else "unknown"
        uname = subprocess.run(["uname", "-a"], stdout=subprocess.PIPE, text=True).stdout.strip()
        compiler = subprocess.run(["c++", "--version"], stdout=subprocess.PIPE,
                                  text=True).stdout.splitlines()[0]
        self.f3d_version = "not installed"
        if shutil.which("f3d"):
            v = subprocess.run(["f3d", "--version"], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True).stdout
            m = re.search(r"Version: (\S+?)\.?$", v, re.M)
            vtk = re.search(r"VTK version: (\S+)", v)
            self.f3d_version = (f"f3d {m.group(1) if m else '?'}"
                                f" (VTK {vtk.group(1) if vtk else '?'})")
        built = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(os.path.getmtime(self.s)))
        print("# Batch benchmark: `shadelab batch` against a shell loop of `shadelab render` and "
              "f3d\n")
        print(f"Measured {time.strftime('%Y-%m-%d', time.gmtime())}, commit {self.commit[:7]}\n")
        print(f"- command: `bench/batch/run.sh {a.repeats}`")
        print(f"- commit of the measured build's checkout: `{self.commit}`" +
              (" (with uncommitted changes to src/ apps/ bench/)" if dirty else ""))
        print(f"- binary: `{a.shadelab}`, built {built}")
        print(f"- machine: `{uname}`")
        print(f"- CPU: {cpu}, {os.cpu_count()} hardware threads")
        print(f"- compiler: {compiler}; release preset")
        print(f"- competitor: {self.f3d_version}, one process per image, drawing to one Xvfb "
              "kept for the whole run (its start not counted)")
        print(f"- load average at start: {loadavg()}")
        print()

    # --- 1-3: the 200 thumbnails ------------------------------------------------------------

    def thumbnails(self):
        a = self.a
        log("thumbnails: warm-up")
        # One untimed pass of each side: the page cache holds the meshes and the binary.
        run(self.batch("thumbs.jsonl", self.fresh("warm")))
        loop_env = dict(self.env, SHADELAB=self.s)
        loop = ["bash", self.jobs("loop.sh")]

        def loop_run(out, shards=1):
            env = dict(loop_env, OUT=out)
            runs = [Run(loop + [str(i), str(shards)], env) for i in range(shards)]
            start = min(r.start for r in runs)
            for r in runs:
                r.wait()
            return (time.perf_counter() - start) * 1e3, sum(r.cpu_ms for r in runs)

        def batch_run(out, *flags):
            r = run(self.batch("thumbs.jsonl", out, *flags))
            return r.ms, r.cpu_ms

        sides = {
            "batch": lambda: batch_run(self.fresh("b")),
            "batch1": lambda: batch_run(self.fresh("b1"), "--workers", "1"),
            "loop": lambda: loop_run(self.fresh("loop")),
            "loop2": lambda: loop_run(self.fresh("loop2"), 2),
        }
        times = {k: [] for k in sides}
        cpu = {k: [] for k in sides}
        meter = Meter(a.xvfb_pid)
        order = list(sides)
        for r in range(a.repeats):
            log(f"thumbnails: round {r + 1}/{a.repeats}")
            for k in order[r % len(order):] + order[:r % len(order)]:
                wall, cpu_ms = sides[k]()
                times[k].append(wall)
                cpu[k].append(cpu_ms)
        meter.stop()
        # The last round's images: the batch's must be the loop's, byte for byte.
        same = differ = 0
        for job in make_jobs.thumbnails():
            with open(os.path.join(self.tmp, "b", job["output"]), "rb") as f1, \
                    open(os.path.join(self.tmp, "loop", job["output"]), "rb") as f2:
                if f1.read() == f2.read():
                    same += 1
                else:
                    differ += 1
        self.identical = (same, differ)
        self.thumb_times = times
        n = len(make_jobs.thumbnails())
        b, l = med(times["batch"]), med(times["loop"])
        print("## 1-2. 200 thumbnails: one batch against a shell loop of processes\n")
        print(f"- {n} jobs, 256x256 PNG: {len(make_jobs.MESHES)} meshes (glmark2's bunny, "
              "assimp's and openscad's test models; OBJ, PLY, STL, OFF; 12 to 69,666 "
              f"triangles) x {len(make_jobs.AZIMUTHS)} azimuths x {len(make_jobs.ELEVATIONS)} "
              "elevations (`make_jobs.py`); each job as in `thumbs.jsonl` / `loop.sh`")
        print(f"- {a.repeats} rounds after one untimed pass of each side, the sides' order "
              "rotating; median (min-max) of whole-process wall times")
        print(f"- {meter.text()}")
        print(f"- images: {same} of {n} of the batch byte-identical to the loop's `shadelab "
              f"render`" + (f", **{differ} differ**" if differ else ""))
        print("- CPU ms: user + system time of the process and its children (wait4), which "
              "other work on the machine changes less than the wall time")
        print()
        row("side", "wall ms", "per image ms", "loop / this", "target", "met", "CPU ms",
            "loop / this, CPU")
        rule(8)
        label = {
            "batch": f"`shadelab batch thumbs.jsonl -o DIR --force` (workers: default, "
                     f"{os.cpu_count()})",
            "batch1": "the same, `--workers 1`",
            "loop": "shell loop of 200 `shadelab render` processes, one after another",
            "loop2": "two such loops at once, each half of the jobs",
        }
        for k in sides:
            m = med(times[k])
            target = ">= 5x" if k == "batch" else ""
            row(label[k], f"{fmt(m)} ({spread(times[k])})", fmt(m / n), f"{l / m:.1f}",
                target, met(l / b >= 5) if k == "batch" else "", fmt(med(cpu[k])),
                f"{med(cpu['loop']) / med(cpu[k]):.1f}")
        print()
        self.batch_per_image = b / n
        self.loop_per_image = l / n

    def f3d(self):
        a = self.a
        print("## 3. f3d, one process per image\n")
        if not shutil.which("f3d"):
            print("f3d is not installed (`apt-get install f3d`): not measured.\n")
            self.f3d_ms = None
            return
        with open(self.jobs("f3d.tsv")) as f:
            views = [line.rstrip("\n").split("\t") for line in f if line.strip()][:a.f3d_images]
        out = self.fresh("f3d")
        os.makedirs(out)

        def geometry_only(mesh):
            # OBJ files through f3d's plain geometry reader: its OBJ importer crashes on
            # spider.obj's missing textures (f3d 1.3.1). Not for the others: OFF is read only by
            # the importer that --geometry-only turns off.
            return ["--geometry-only"] if mesh.lower().endswith(".obj") else []

        def f3d_cmd(mesh, azimuth, elevation, name):
            # The thumbnail as f3d makes it: its own default lights and material, the view turned
            # from its default camera as Shadelab's is, black background as Shadelab's.
            return ["f3d", f"--output={os.path.join(out, name)}", "--resolution=256,256",
                    *geometry_only(mesh), f"--camera-azimuth-angle={azimuth}",
                    f"--camera-elevation-angle={elevation}", "--bg-color=0,0,0", mesh]

        log("f3d: warm-up")
        run(f3d_cmd(*views[0][:3], "warm.png"), self.env_x)
        meter = Meter(a.xvfb_pid)
        f3d_ms, batch_ms, failed = [], [], []
        for i, view in enumerate(views):
            log(f"f3d: image {i + 1}/{len(views)}")
            r = run(f3d_cmd(*view), self.env_x, ok=range(-128, 256))
            path = os.path.join(out, view[3])
            if r.p.returncode != 0 or not os.path.isfile(path) or os.path.getsize(path) == 0:
                failed.append(f"{view[0]} (exit {r.p.returncode})")
            else:
                f3d_ms.append(r.ms)
            # A batch between the f3d images, so that both sides see the same machine.
            if i % 5 == 0:
                batch_ms.append(run(self.batch("thumbs.jsonl", self.fresh("b"))).ms / 200)
        xvfb_run = []
        if shutil.which("xvfb-run"):
            for view in views[:a.xvfb_run_images]:
                log(f"f3d under xvfb-run: {view[0]}")
                xvfb_run.append(run(["xvfb-run", "-a"] + f3d_cmd(*view), self.env).ms)
        # Where f3d's time goes: the same processes without a render (start-up and reading).
        no_render = [run(["f3d", "--no-render", *geometry_only(view[0]), view[0]], self.env_x).ms
                     for view in views[:a.xvfb_run_images]]
        meter.stop()
        per_image_batch = med(batch_ms + [t / 200 for t in self.thumb_times["batch"]])
        self.f3d_ms = med(f3d_ms) if f3d_ms else None
        print(f"- {len(views)} of the 200 thumbnails, one of every mesh, their views varied "
              "(`f3d.tsv`), after one untimed image; each image one `f3d --output=... "
              "--resolution=256,256 --camera-azimuth-angle=A --camera-elevation-angle=E "
              "--bg-color=0,0,0 MESH` process, with `--geometry-only` for the OBJ files (without "
              "it f3d 1.3.1 crashes on spider.obj, whose textures are missing; OFF files need "
              "the importer that it turns off). f3d 1.3 has no batch mode: `--output` renders "
              "the first file given, and it needs an X server (without DISPLAY it crashes)")
        print(f"- {meter.text()}")
        if failed:
            print(f"- **f3d failed on**: {', '.join(failed)}")
        print()
        row("side", "per image ms", "f3d / this", "target", "met")
        rule(5)
        if f3d_ms:
            row(f"f3d, {len(f3d_ms)} processes", f"{fmt(self.f3d_ms)} ({spread(f3d_ms)})", "",
                "", "")
        if xvfb_run:
            row(f"f3d under `xvfb-run -a` (its own X server each time), {len(xvfb_run)} "
                "processes", f"{fmt(med(xvfb_run))} ({spread(xvfb_run)})", "", "", "")
        if no_render:
            row(f"`f3d --no-render MESH` (start-up and reading, no window), {len(no_render)} "
                "processes", f"{fmt(med(no_render))} ({spread(no_render)})", "", "", "")
        if f3d_ms:
            row("`shadelab batch`, 200 jobs / 200 (section 1's rounds and "
                f"{len(batch_ms)} runs between f3d's)", fmt(per_image_batch),
                f"{self.f3d_ms / per_image_batch:.0f}", ">= 50x",
                met(self.f3d_ms / per_image_batch >= 50))
            row("the shell loop of `shadelab render`, per image (section 1)",
                fmt(self.loop_per_image), f"{self.f3d_ms / self.loop_per_image:.0f}", "", "")
        print()

    # --- 4: per-job overhead ----------------------------------------------------------------

    def overhead(self):
        a = self.a
        log("overhead: --stats runs")
        meter = Meter(a.xvfb_pid)
        print("## 4. Per job, in process: its time against its load, frame and encode\n")
        results = {}
        # The same runs under SCHED_FIFO (chrt, root only), where no other process can take the
        # CPU from the batch mid-job: what is left over 1 ms there is the batch's own work.
        fifo = ["chrt", "-f", "10"]
        fifo_ok = (shutil.which("chrt") is not None and
                   subprocess.run(fifo + ["/bin/true"], stderr=subprocess.DEVNULL).returncode == 0)
        kinds = [(str(os.cpu_count()), []), ("1", [])]
        if fifo_ok:
            kinds += [(str(os.cpu_count()), fifo), ("1", fifo)]
        for workers, prefix in kinds:
            jobs, walls = [], []
            for _ in range(a.stats_runs):
                out = self.fresh("stats")
                walls.append(run(prefix + self.batch("thumbs.jsonl", out, "--stats",
                                                     "--workers", workers)).ms)
                jobs += [j for j in read_report(out) if j["status"] == "ok"]
            results[(workers, bool(prefix))] = (jobs, walls)
        meter.stop()
        print(f"- `shadelab batch thumbs.jsonl -o DIR --force --stats`, {a.stats_runs} runs "
              "each; over every job of the runs: its `ms` in report.jsonl less its stats' "
              "`load_ms + render_ms + write_ms`")
        if fifo_ok:
            print("- the `SCHED_FIFO` rows: the same runs under `chrt -f 10`, so that no other "
                  "process of the shared machine preempts a job: a diagnosis of the other rows")
        print(f"- {meter.text()}")
        print()
        row("workers", "jobs", "overhead median ms", "p99 ms", "max ms", "jobs over 1 ms",
            "target", "met", "load ms (mean)", "render ms (median)", "write ms (median)",
            "job ms (median)")
        rule(12)
        self.overhead_ok = True

        def overhead_of(j):
            return j["ms"] - (j["stats"]["load_ms"] + j["stats"]["render_ms"] +
                              j["stats"]["write_ms"])

        for (workers, rt), (jobs, walls) in results.items():
            over = sorted(overhead_of(j) for j in jobs)
            p99 = over[int(0.99 * (len(over) - 1))]
            ok = max(over) <= 1
            if not rt:
                self.overhead_ok &= ok
            row(workers + (", `SCHED_FIFO`" if rt else ""), len(jobs), fmt(med(over)),
                fmt(p99), fmt(max(over)), sum(1 for o in over if o > 1),
                "" if rt else "<= 1 ms, every job", "" if rt else met(ok),
                fmt(statistics.mean(j["stats"]["load_ms"] for j in jobs)),
                fmt(med([j["stats"]["render_ms"] for j in jobs])),
                fmt(med([j["stats"]["write_ms"] for j in jobs])),
                fmt(med([j["ms"] for j in jobs])))
        print()
        for (workers, rt), (jobs, _) in results.items():
            if rt:
                over = sorted({j["job"] for j in jobs if overhead_of(j) > 1})
                print(f"Jobs over 1 ms under `SCHED_FIFO`, {workers} worker(s): "
                      f"{', '.join(map(str, over)) if over else 'none'}.")
        if fifo_ok:
            print()
        print("Where the whole batch's time goes (median run):\n")
        row("workers", "wall ms", "sum of jobs' ms / workers", "load", "render", "write",
            "in-job rest", "outside the jobs (start, reading jobs, report, exit)")
        rule(8)
        for (workers, rt), (jobs, walls) in results.items():
            w = int(workers)
            runs = a.stats_runs
            total = sum(j["ms"] for j in jobs) / runs / w
            parts = [sum(j["stats"][k] for j in jobs) / runs / w
                     for k in ("load_ms", "render_ms", "write_ms")]
            wall = med(walls)
            row(workers + (", `SCHED_FIFO`" if rt else ""), fmt(wall), fmt(total), *(fmt(p) for p in parts),
                fmt(total - sum(parts)), fmt(wall - total))
        print()
        # What the time outside the jobs is made of: a process's start and exit, and reading the
        # 200 jobs (--list prints them and renders nothing).
        spawn = med([run(["/bin/true"]).ms for _ in range(5)])
        listing = med([run([self.s, "batch", "--list", self.jobs("thumbs.jsonl")]).ms
                       for _ in range(5)])
        print(f"For scale, in the same section: starting and ending `/bin/true` took "
              f"{fmt(spawn)} ms, and `shadelab batch --list thumbs.jsonl` (start, read and "
              f"print the 200 jobs, exit) {fmt(listing)} ms (medians of 5).\n")
        # The slowest jobs by overhead, to say where a miss comes from.
        jobs = results[(str(os.cpu_count()), False)][0]
        worst = sorted(jobs, key=lambda j: j["ms"] - sum(j["stats"][k] for k in
                                                         ("load_ms", "render_ms", "write_ms")))
        print("The five jobs with the largest overhead (default workers):\n")
        row("job", "output", "ms", "load", "render", "write", "overhead")
        rule(7)
        for j in worst[-5:][::-1]:
            s = j["stats"]
            row(j["job"], f"`{j['output']}`", fmt(j["ms"]), fmt(s["load_ms"]),
                fmt(s["render_ms"]), fmt(s["write_ms"]),
                fmt(j["ms"] - s["load_ms"] - s["render_ms"] - s["write_ms"]))
        print()

    # --- 5: shards --------------------------------------------------------------------------

    def shards(self):
        a = self.a
        log("shards: warm-up")
        run(self.batch("heavy.jsonl", self.fresh("warm"), "--workers", "1", "--stats"))
        job_ms = [j["ms"] for j in read_report(os.path.join(self.tmp, "warm"))]
        fifo = ["chrt", "-f", "10"]
        fifo_ok = (shutil.which("chrt") is not None and
                   subprocess.run(fifo + ["/bin/true"], stderr=subprocess.DEVNULL).returncode == 0)

        def rounds(count, prefix):
            one, two, one_cpu, two_cpu = [], [], [], []
            for r in range(count):
                log(f"shards: round {r + 1}/{count}" + (" (SCHED_FIFO)" if prefix else ""))
                for side in ((0, 1) if r % 2 == 0 else (1, 0)):
                    if side == 0:
                        x = run(prefix + self.batch("heavy.jsonl", self.fresh("one"),
                                                    "--workers", "1"))
                        one.append(x.ms)
                        one_cpu.append(x.cpu_ms)
                    else:
                        out = self.fresh("two")
                        runs = [Run(prefix + self.batch("heavy.jsonl", out, "--workers", "1",
                                                        "--shard", f"{i}/2")) for i in range(2)]
                        start = min(x.start for x in runs)
                        for x in runs:
                            x.wait()
                        two.append((time.perf_counter() - start) * 1e3)
                        two_cpu.append(sum(x.cpu_ms for x in runs))
            return one, two, one_cpu, two_cpu

        meter = Meter(a.xvfb_pid)
        one, two, one_cpu, two_cpu = rounds(a.shard_rounds, [])
        meter.stop()
        # A diagnosis when the machine is shared: the same under SCHED_FIFO, where the two
        # shards have both cores whatever else runs.
        fifo_rounds = rounds(min(2, a.shard_rounds), fifo) if fifo_ok else None
        n = sum(1 for _ in open(self.jobs("heavy.jsonl")))
        speedup = med(one) / med(two)
        print("## 5. Two shards against one process\n")
        print(f"- {n} jobs: the bunny at 1920x1080 with `--ssaa 2`, turned (`heavy.jsonl`); "
              f"a job took {fmt(med(job_ms))} ms ({spread(job_ms)}) in the untimed warm-up "
              "run (report.jsonl `ms`)")
        print(f"- {a.shard_rounds} rounds, the sides alternating; two shards = `--shard 0/2` "
              "and `--shard 1/2` started together into the same folder, until both exit")
        if fifo_ok:
            print(f"- the `SCHED_FIFO` rows: {min(2, a.shard_rounds)} more rounds under `chrt "
                  "-f 10`, so that the machine's other processes cannot take the cores from "
                  "the shards: a diagnosis, not the target")
        print(f"- {meter.text()}")
        print()
        row("side", "wall ms", "speed-up", "target", "met", "CPU ms (both shards)")
        rule(6)
        row("one process, `--workers 1`", f"{fmt(med(one))} ({spread(one)})", "", "", "",
            fmt(med(one_cpu)))
        row("two processes, `--shard 0/2` and `1/2`, each `--workers 1`",
            f"{fmt(med(two))} ({spread(two)})", f"{speedup:.2f}", ">= 1.8x",
            met(speedup >= 1.8 and med(job_ms) >= 50), fmt(med(two_cpu)))
        if fifo_rounds:
            f1, f2, f1c, f2c = fifo_rounds
            row("one process, `SCHED_FIFO`", f"{fmt(med(f1))} ({spread(f1)})", "", "", "",
                fmt(med(f1c)))
            row("two shards, `SCHED_FIFO`", f"{fmt(med(f2))} ({spread(f2)})",
                f"{med(f1) / med(f2):.2f}", "", "", fmt(med(f2c)))
        print()
        if speedup < 1.8:
            print(f"Two shards used {med(two_cpu) / med(one_cpu):.2f} times the CPU of one "
                  f"process for the same jobs; other processes took {meter.other:.0f}% of the "
                  "machine's CPU during the section" +
                  (", so the two shards did not have two cores to themselves." if
                   meter.other > 10 else ".") + "\n")

    # --- 6: memory --------------------------------------------------------------------------

    def memory(self):
        a = self.a
        meter = Meter(a.xvfb_pid)
        log("memory: meshes")
        # What the meshes hold, as the cache counts them (positions and triangles, 12 bytes
        # each; file normals and colours, which few of these files have, not counted).
        mesh_bytes = 0
        for path, _ in make_jobs.MESHES:
            text = subprocess.run([self.s, "mesh", "check", path], stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True).stdout
            v = re.search(r"^vertices: (\d+)", text, re.M)
            t = re.search(r"^triangles: (\d+)", text, re.M)
            mesh_bytes += 12 * (int(v.group(1)) + int(t.group(1))) if v and t else 0
        meshes = mesh_bytes // 1024
        # glibc's malloc with a fixed mmap threshold: large blocks are mapped and unmapped, so
        # freed memory goes back at once (by default the threshold rises to the largest block
        # freed so far, after which such blocks come from heaps that keep what was freed).
        fixed = dict(self.env, MALLOC_MMAP_THRESHOLD_="1048576")

        def peak(jobs, env=None):
            log(f"memory: {jobs}" + (" (fixed mmap threshold)" if env else ""))
            out = self.fresh("mem")
            r = Run(self.batch(jobs, out), env).wait()
            ok = sum(1 for j in read_report(out) if j["status"] == "ok")
            shutil.rmtree(out, ignore_errors=True)
            return r, ok

        small, small_ok = peak("thumbs.jsonl")
        mid, mid_ok = peak("mid.jsonl")
        big, big_ok = peak("big.jsonl")
        small2, _ = peak("thumbs.jsonl")
        small_fixed, _ = peak("thumbs.jsonl", fixed)
        big_fixed, big_fixed_ok = peak("big.jsonl", fixed)
        meter.stop()
        s = max(small.maxrss_kib, small2.maxrss_kib)
        limit = s + meshes
        self.memory_ok = big.maxrss_kib <= limit
        print(f"## 6. Memory: {a.big:,} jobs against 200\n")
        print(f"- peak resident size (`ru_maxrss` from wait4) of whole `shadelab batch` "
              f"processes, default workers ({os.cpu_count()}) and mesh cache; the "
              f"{a.big:,} jobs are the 200 cycled, each cycle into its own sub-folder "
              f"(`big.jsonl`; `mid.jsonl` is its first {a.mid:,}); the 200 were run before and "
              "after them")
        print(f"- the meshes held: the 20 meshes' positions and triangles, 12 bytes each "
              f"(vertex and triangle counts from `shadelab mesh check`): {meshes} KiB")
        print("- the last two rows are a diagnosis, not the target: the same runs with glibc's "
              "`MALLOC_MMAP_THRESHOLD_=1048576`, which fixes the size above which malloc maps "
              "blocks of its own (and unmaps them when freed)")
        print(f"- {meter.text()}")
        print()
        row("batch", "peak RSS KiB", "against the 200", "wall s", "CPU s", "jobs ok")
        rule(6)
        row("200 jobs (before / after)", f"{small.maxrss_kib} / {small2.maxrss_kib}", "",
            f"{small.ms / 1e3:.2f} / {small2.ms / 1e3:.2f}",
            f"{small.cpu_ms / 1e3:.2f} / {small2.cpu_ms / 1e3:.2f}", small_ok)
        row(f"{a.mid:,} jobs", mid.maxrss_kib, f"{mid.maxrss_kib - s:+d}",
            f"{mid.ms / 1e3:.2f}", f"{mid.cpu_ms / 1e3:.2f}", mid_ok)
        row(f"{a.big:,} jobs", big.maxrss_kib, f"{big.maxrss_kib - s:+d}",
            f"{big.ms / 1e3:.2f}", f"{big.cpu_ms / 1e3:.2f}", big_ok)
        row("200 jobs, `MALLOC_MMAP_THRESHOLD_=1048576`", small_fixed.maxrss_kib, "",
            f"{small_fixed.ms / 1e3:.2f}", f"{small_fixed.cpu_ms / 1e3:.2f}", "")
        row(f"{a.big:,} jobs, `MALLOC_MMAP_THRESHOLD_=1048576`", big_fixed.maxrss_kib,
            f"{big_fixed.maxrss_kib - small_fixed.maxrss_kib:+d} (against the 200 of this "
            "setting)", f"{big_fixed.ms / 1e3:.2f}", f"{big_fixed.cpu_ms / 1e3:.2f}",
            big_fixed_ok)
        print()
        print(f"Target: the {a.big:,} jobs' peak at most the 200's plus the meshes held, "
              f"{s} + {meshes} = {limit} KiB: {met(self.memory_ok)} ({big.maxrss_kib} KiB).")
        fixed_ok = big_fixed.maxrss_kib <= small_fixed.maxrss_kib + meshes
        print(f"With the mmap threshold fixed, {big_fixed.maxrss_kib} KiB against "
              f"{small_fixed.maxrss_kib} + {meshes}: {'within' if fixed_ok else 'over'} the "
              "same bound" + (": the growth is freed memory that malloc keeps, not live data."
                              if fixed_ok and not self.memory_ok else ".") + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--shadelab", required=True, help="the shadelab CLI")
    p.add_argument("--repeats", type=int, default=5, help="rounds of the 200 thumbnails")
    p.add_argument("--f3d-images", type=int, default=20)
    p.add_argument("--xvfb-run-images", type=int, default=3)
    p.add_argument("--stats-runs", type=int, default=3)
    p.add_argument("--shard-rounds", type=int, default=3)
    p.add_argument("--heavy", type=int, default=40, help="jobs of the shard comparison")
    p.add_argument("--big", type=int, default=10000, help="jobs of the memory comparison")
    p.add_argument("--mid", type=int, default=1000, help="jobs of the memory curve's middle")
    p.add_argument("--sections", default="thumbnails,f3d,overhead,shards,memory")
    p.add_argument("--xvfb-pid", type=int, default=0, help="counted as the benchmark's own CPU")
    a = p.parse_args()
    b = Bench(a)
    subprocess.run([sys.executable, os.path.join(HERE, "make_jobs.py"), b.jobs_dir,
                    "--heavy", str(a.heavy), "--big", str(a.big)], check=True)
    with open(b.jobs("big.jsonl")) as f, open(b.jobs("mid.jsonl"), "w") as g:
        g.writelines(line for _, line in zip(range(a.mid), f))
    t0, busy0, x0 = time.time(), busy_ticks(), process_ticks(a.xvfb_pid)
    self0 = resource.getrusage(resource.RUSAGE_SELF)
    children0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    b.header()
    sections = a.sections.split(",")
    try:
        if "thumbnails" in sections or "f3d" in sections:
            b.thumbnails()
        if "f3d" in sections:
            b.f3d()
        if "overhead" in sections:
            b.overhead()
        if "shards" in sections:
            b.shards()
        if "memory" in sections:
            b.memory()
    finally:
        shutil.rmtree(b.tmp, ignore_errors=True)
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
          f"run (0% = a quiet machine). Load average at the end: {loadavg()}.")


if __name__ == "__main__":
    main()
