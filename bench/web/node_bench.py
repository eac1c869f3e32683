#!/usr/bin/python3
"""The WebAssembly build against the native renderer in node, in one run (bench/web/run.sh).

  bench/web/node_bench.py identity [--native SHADELAB] [--wasm JS]
      renders every case of bench/identity/cases.txt with the native `shadelab render` (PPM)
      and with tests/web/wasm_render_check.cpp built for WebAssembly, and compares the RGB bytes;
      exits 1 on any difference.
  bench/web/node_bench.py speed [--native SHADELAB] [--wasm JS] [--wasm-threads JS]
      [--rounds R] [--frames N]
      the median frame time of each scene, native `SHADELAB_ISA=sse2 shadelab bench` against
      the WebAssembly build, alternating, one thread each (and the threaded build on two against
      native on two); prints a Markdown table with the ratios and the machine's load.
"""

import argparse
import json
import os
import shlex
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "bench"))
from bench_common import busy_ticks, loadavg, log, rule, row  # noqa: E402

BUNNY = "/usr/share/glmark2/models/bunny.obj"
NODE = ["/usr/bin/node", "--no-experimental-fetch"]
# The scenes of the speed target: the bunny at 800x600 with Phong and the one default
# light, the demo scene, and a gallery figure's scene.
SPEED_SCENES = [
    ("bunny 800x600 Phong, one light", [BUNNY, "--size", "800x600"]),
    ("demo scene", []),
    ("gallery 03_specular", ["--scene", "scenes/gallery/03_specular.toml"]),
]


def fnv1a(data):
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def ppm_pixels(path):
    with open(path, "rb") as f:
        data = f.read()
    # "P6\nW H\n255\n" then the rows.
    fields, at = [], 0
    while len(fields) < 4:
        while data[at : at + 1].isspace():
            at += 1
        start = at
        while not data[at : at + 1].isspace():
            at += 1
        fields.append(data[start:at])
    return int(fields[1]), int(fields[2]), data[at + 1 :]


def cases():
    out = []
    with open(os.path.join(ROOT, "bench", "identity", "cases.txt")) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, _, args = line.partition(" ")
            out.append((name, shlex.split(args.replace("$BUNNY", BUNNY))))
    return out


def run_wasm(js, jobs, frames=0):
    cmd = NODE + [js] + (["--frames", str(frames)] if frames else [])
    for args in jobs:
        cmd += ["--"] + args
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(cmd[:4])} ...: exit {result.returncode}\n{result.stderr}")
    return [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]


def identity(a):
    work = tempfile.mkdtemp(prefix="shadelab-web-identity-")
    todo = cases()
    wasm = run_wasm(a.wasm, [args for _, args in todo])
    different = 0
    for (name, args), w in zip(todo, wasm):
        out = os.path.join(work, name + ".ppm")
        subprocess.run([a.native, "render"] + args + ["-o", out], cwd=ROOT, check=True,
                       capture_output=True)
        width, height, pixels = ppm_pixels(out)
        native = (width, height, fnv1a(pixels))
        mine = (w["width"], w["height"], w["fnv1a"])
        if native != mine:
            different += 1
            print(f"DIFFERENT: {name}: native {native}, WebAssembly {mine}")
        os.unlink(out)
    os.rmdir(work)
    print(f"{len(todo)} images compared, {different} different")
    return 1 if different else 0


def native_ms(native, args, frames, threads):
    env = dict(os.environ, SHADELAB_ISA="sse2")
    out = subprocess.run([native, "bench"] + args + ["--frames", str(frames), "--threads",
                         str(threads)], cwd=ROOT, env=env, capture_output=True, text=True,
                         check=True).stdout
    return json.loads(out.strip().splitlines()[-1])["median_ms"]


def speed(a):
    busy0 = busy_ticks()
    ticks0 = os.times()
    print(f"load average before: {loadavg()}\n")
    row("scene", "threads", "native sse2 ms", "WebAssembly ms", "ratio (wasm / native)")
    rule(5)
    results = []
    for name, args in SPEED_SCENES:
        variants = [(1, a.wasm)] + ([(2, a.wasm_threads)] if a.wasm_threads else [])
        for threads, js in variants:
            nat, web = [], []
            for r in range(a.rounds):  # alternating, so that a change of load hits both
                nat.append(native_ms(a.native, args, a.frames, threads))
                web.append(run_wasm(js, [args + ["--threads", str(threads)]], a.frames)[0]
                           ["median_ms"])
                log(f"{name} threads {threads} round {r}: native {nat[-1]:.2f} ms, "
                    f"wasm {web[-1]:.2f} ms")
            n, w = statistics.median(nat), statistics.median(web)
            results.append((name, threads, n, w))
            row(name, threads, f"{n:.2f}", f"{w:.2f}", f"{w / n:.2f}x")
    wall = os.times().elapsed - ticks0.elapsed
    busy = (busy_ticks() - busy0) / os.sysconf("SC_CLK_TCK")
    print(f"\nmachine busy {busy / wall:.2f} of {os.cpu_count()} CPUs during the run "
          f"({wall:.0f} s, including this benchmark); load average after: {loadavg()}")
    if a.wasm_threads:
        for name, args in SPEED_SCENES:
            one = next(w for s, t, _, w in results if s == name and t == 1)
            two = next(w for s, t, _, w in results if s == name and t == 2)
            print(f"{name}: threaded build on 2 threads {one / two:.2f}x the single-threaded")
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("what", choices=["identity", "speed"])
    p.add_argument("--native", default=os.path.join(ROOT, "build/release/shadelab"))
    p.add_argument("--wasm", default=os.path.join(ROOT, "build/web-st/wasm_render_check.js"))
    p.add_argument("--wasm-threads", default=None)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--frames", type=int, default=20)
    a = p.parse_args()
    sys.exit(identity(a) if a.what == "identity" else speed(a))


if __name__ == "__main__":
    main()
