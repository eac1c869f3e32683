"""Shadelab from Python for batch users: import shadelab, load the bunny and render it with the
scene's options straight to a PNG with render(..., output=), the CLI's writer: no NumPy array,
so NumPy is never imported (checked: the job fails if it was). With --phases it prints, as one
JSON line, what each step took in ms."""

import time

_start = time.perf_counter()
import os  # noqa: E402
import sys  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
_phases = "--phases" in sys.argv
if _phases:
    sys.argv.remove("--phases")
import shadelab  # noqa: E402

import scene  # noqa: E402

_imported = time.perf_counter()


def main(argv):
    args = scene.job_arguments(argv)
    options = scene.python_options(args.width, args.height)
    t0 = time.perf_counter()
    mesh = shadelab.load_mesh(scene.BUNNY)
    t1 = time.perf_counter()
    shadelab.render(mesh, output=args.out, **options)
    t2 = time.perf_counter()
    if "numpy" in sys.modules:
        sys.exit("job_shadelab_file.py: NumPy was imported")
    if _phases:
        import json

        ms = lambda a, b: round((b - a) * 1e3, 2)  # noqa: E731
        print(json.dumps({"import shadelab": ms(_start, _imported), "load_mesh": ms(t0, t1),
                          "render(output=)": ms(t1, t2)}))


if __name__ == "__main__":
    main(sys.argv[1:])
