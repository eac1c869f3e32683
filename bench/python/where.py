"""Where a Python frame's time goes, for when section 1 misses its target: cProfile over frames of
Renderer.render (the bunny scene of scene.py), split into the Python-level functions of the
shadelab package (option translation, wrappers) and the calls into the compiled extension
(argv -> Scene, the render, the image pool), each with its time per frame. Prints Markdown.

  PYTHONPATH=build/release/python /usr/bin/python3 bench/python/where.py \
      [--frames N] [--mode mesh|path]"""

import cProfile
import os
import pstats
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shadelab

import scene


def main(argv):
    frames, mode = 200, "mesh"
    it = iter(argv)
    for a in it:
        if a == "--frames":
            frames = int(next(it))
        elif a == "--mode":
            mode = next(it)
        else:
            raise SystemExit(f"unexpected argument {a!r}")
    options = scene.python_options()
    subject = shadelab.load_mesh(scene.BUNNY) if mode == "mesh" else scene.BUNNY
    renderer = shadelab.Renderer()
    for _ in range(5):
        renderer.render(subject, **options)
    plain = scene.frame_loop(lambda: renderer.render(subject, **options), frames, 0)
    profile = cProfile.Profile(time.perf_counter)
    profile.enable()
    for _ in range(frames):
        renderer.render(subject, **options)
    profile.disable()
    stats = pstats.Stats(profile)
    rows = []
    for (path, line, name), (cc, nc, tt, ct, callers) in stats.stats.items():
        rows.append((tt, ct, nc, f"{os.path.basename(path)}:{line}({name})" if line else name))
    rows.sort(reverse=True)
    print(f"Renderer.render({mode}) without the profiler: median {scene.median(plain):.3f} ms "
          f"a frame over {frames} frames\n")
    print("| function | calls a frame | own ms a frame | with callees ms a frame |")
    print("|---|---|---|---|")
    for tt, ct, nc, name in rows[:15]:
        print(f"| `{name}` | {nc / frames:.1f} | {tt * 1e3 / frames:.4f} | "
              f"{ct * 1e3 / frames:.4f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
