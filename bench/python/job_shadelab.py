"""Shadelab from Python: import shadelab, load the bunny, render it with the scene's options and
save a PNG with the project's encoder. A frame = one Renderer.render call of a kept Renderer on
the loaded Mesh (the image comes back as a NumPy array). With --phases it prints, as one JSON
line, what each step took in ms (NumPy's import apart from the rest of shadelab's)."""

import time

_start = time.perf_counter()
import os  # noqa: E402
import sys  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
_phases = "--phases" in sys.argv
if _phases:
    sys.argv.remove("--phases")
    import numpy  # noqa: F401,E402  (timed apart: shadelab imports it anyway)
_numpy = time.perf_counter()
import shadelab  # noqa: E402

import scene  # noqa: E402

_imported = time.perf_counter()


def main(argv):
    args = scene.job_arguments(argv)
    options = scene.python_options(args.width, args.height)
    t0 = time.perf_counter()
    mesh = shadelab.load_mesh(scene.BUNNY)
    t1 = time.perf_counter()
    image = shadelab.render(mesh, **options)
    t2 = time.perf_counter()
    shadelab.save_image(image, args.out)
    t3 = time.perf_counter()
    if _phases:
        import json

        ms = lambda a, b: round((b - a) * 1e3, 2)  # noqa: E731
        print(json.dumps({"import numpy": ms(_start, _numpy),
                          "import shadelab (the rest)": ms(_numpy, _imported),
                          "load_mesh": ms(t0, t1), "render": ms(t1, t2),
                          "save_image": ms(t2, t3)}))
    if args.frames:
        renderer = shadelab.Renderer()
        scene.print_frames(scene.frame_loop(lambda: renderer.render(mesh, **options),
                                            args.frames, args.warmup))


if __name__ == "__main__":
    main(sys.argv[1:])
