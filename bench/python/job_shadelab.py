"""Shadelab from Python: import shadelab, load the bunny, render it with the scene's options and
save a PNG with the project's encoder. A frame = one Renderer.render call of a kept Renderer on
the loaded Mesh (the image comes back as a NumPy array)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shadelab

import scene


def main(argv):
    args = scene.job_arguments(argv)
    options = scene.python_options(args.width, args.height)
    mesh = shadelab.load_mesh(scene.BUNNY)
    shadelab.save_image(shadelab.render(mesh, **options), args.out)
    if args.frames:
        renderer = shadelab.Renderer()
        scene.print_frames(scene.frame_loop(lambda: renderer.render(mesh, **options),
                                            args.frames, args.warmup))


if __name__ == "__main__":
    main(sys.argv[1:])
