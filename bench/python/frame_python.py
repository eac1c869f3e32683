"""The frame of issue 21's first speed target: Renderer.render of the bunny from Python, timed
by perf_counter around the call, after warm-up frames, as `shadelab bench` times its kept C++
Renderer. Prints one JSON line with the frame times and what the returned images' memory is.

  frame_python.py [--frames N] [--warmup W] [--mode mesh|path] [--check-pixels FILE.ppm]

--mode mesh (the default) renders a Mesh loaded once, as `shadelab bench` loads its meshes once;
--mode path passes the bunny's path each frame (the Renderer keeps the mesh it loaded).
--check-pixels compares the image with a binary PPM the CLI wrote of the same scene."""

import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np
import shadelab

import scene


def base_chain(a):
    """The types from the array down to the object that owns its memory, and whether any array
    on the way owns (so copied) the pixels."""
    chain, owns = [], False
    while a is not None:
        chain.append(type(a).__name__)
        if isinstance(a, np.ndarray):
            owns = owns or a.flags.owndata
            a = a.base
        else:
            break
    return chain, owns


def main(argv):
    frames, warmup, mode, check = 30, 3, "mesh", None
    it = iter(argv)
    for a in it:
        if a == "--frames":
            frames = int(next(it))
        elif a == "--warmup":
            warmup = int(next(it))
        elif a == "--mode":
            mode = next(it)
        elif a == "--check-pixels":
            check = next(it)
        else:
            raise SystemExit(f"unexpected argument {a!r}")
    options = scene.python_options()
    subject = shadelab.load_mesh(scene.BUNNY) if mode == "mesh" else scene.BUNNY
    renderer = shadelab.Renderer()
    times = scene.frame_loop(lambda: renderer.render(subject, **options), frames, warmup)

    # Where the returned images live: as a loop that keeps the last image sees them. A pool of
    # buffers shows as a few addresses in turn; a copy per frame as an array that owns its data.
    addresses = []
    image = None
    for _ in range(12):
        image = renderer.render(subject, **options)
        addresses.append(image.__array_interface__["data"][0])
    chain, owns = base_chain(image)
    result = dict(frames=len(times), median_ms=round(scene.median(times), 3),
                  min_ms=round(min(times), 3), max_ms=round(max(times), 3), mode=mode,
                  image_type=type(image).__name__, dtype=str(image.dtype), shape=list(image.shape),
                  distinct_addresses=len(set(addresses)), address_cycle=len(set(addresses[-4:])),
                  base_chain=chain, an_array_owns_the_pixels=owns,
                  writeable=bool(image.flags.writeable))
    # Does one render() call cost what its pixels cost? Time fresh images against the pool:
    # a frame whose image stays alive keeps its buffer from the pool.
    kept, t = [], []
    for _ in range(6):
        s = time.perf_counter()
        kept.append(renderer.render(subject, **options))
        t.append((time.perf_counter() - s) * 1e3)
    result["kept_images_median_ms"] = round(scene.median(t), 3)
    result["kept_images_distinct_addresses"] = len({k.__array_interface__["data"][0] for k in kept})
    del kept
    if check:
        with open(check, "rb") as f:
            data = f.read()
        # binary PPM "P6\nW H\n255\n" + pixels
        parts = data.split(b"\n", 3)
        w, h = (int(x) for x in parts[1].split())
        ppm = np.frombuffer(parts[3], dtype=np.uint8).reshape(h, w, 3)
        result["same_pixels_as_cli"] = bool(np.array_equal(np.asarray(image), ppm))
    print(json.dumps(result))


if __name__ == "__main__":
    main(sys.argv[1:])
