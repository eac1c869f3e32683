"""Rendering in a loop grows memory by nothing measurable, and dropped images give it back.

RSS is read from /proc/self/statm. Each test runs in a fresh interpreter (a child process), so
that what other tests of this file left allocated does not blur the figures, and reports its
numbers as one line that the test reads back.
"""

import os
import subprocess
import sys
import textwrap

import pytest

from conftest import BUNNY

MIB = 1 << 20


def child(code):
    """Runs code (which prints 'KEY VALUE' lines) in a fresh interpreter; returns the values."""
    prelude = textwrap.dedent("""
        import gc, os, numpy as np, shadelab
        def rss():
            with open("/proc/self/statm") as f:
                return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
        """)
    proc = subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)],
                          capture_output=True, text=True, timeout=300, env=dict(os.environ),
                          check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    values = {}
    for line in proc.stdout.splitlines():
        key, value = line.split()
        values[key] = float(value)
    return values


# The bound: a 128x96 RGB image is 36 KiB, so 1,000 leaked frames would be 36 MiB and even one
# leaked small object a frame (a few hundred bytes) would pass 256 KiB; 1 MiB leaves room for
# the allocator's own growth of its arenas.
LOOP_BOUND = 1 * MIB


# 1,000 frames of a sphere, and (for time) 300 of the bunny, whose normals are the costly part
# that the Renderer keeps.
@pytest.mark.parametrize("mesh,frames", [("sphere:32:64", 1000), (str(BUNNY), 300)])
def test_a_thousand_frames_from_a_renderer_grow_rss_by_almost_nothing(mesh, frames):
    values = child(f"""
        renderer = shadelab.Renderer()
        mesh = {mesh!r}
        # Warm-up: the renderer's buffers, the mesh cache, the image pool, NumPy's own caches.
        for i in range(50):
            image = renderer.render(mesh, size=(128, 96), shininess=1 + i % 50)
        del image
        gc.collect()
        before = rss()
        total = 0
        for i in range({frames}):
            image = renderer.render(mesh, size=(128, 96), shininess=1 + i % 50)
            total += int(image[48, 64, 0])
        del image
        gc.collect()
        print("grew", rss() - before)
        print("before", before)
        """)
    assert values["grew"] < LOOP_BOUND, values


def test_frames_with_data_images_and_module_render_do_not_leak():
    # 500 of each: data images (three arrays a frame) from a Renderer, and module-level renders.
    values = child("""
        renderer = shadelab.Renderer()
        def frame(i):
            f = renderer.render("torus:1:0.3", size=(128, 96), depth=True, normal=True,
                                object_id=True, azimuth=i % 360)
            g = shadelab.render("cube", size=(32, 24), ks=0.01 * (i % 100))
            return float(f.depth[48, 64]) + float(g[12, 16, 0])
        for i in range(50):
            frame(i)
        gc.collect()
        before = rss()
        for i in range(500):
            frame(i)
        gc.collect()
        print("grew", rss() - before)
        """)
    assert values["grew"] < LOOP_BOUND, values


def test_errors_in_a_loop_do_not_leak():
    values = child("""
        renderer = shadelab.Renderer()
        def fail(i):
            for call in (lambda: renderer.render("cube", shading="phongg"),
                         lambda: renderer.render("/nonexistent/%d.obj" % i),
                         lambda: renderer.render("cube", size=(100000, 100000)),
                         lambda: shadelab.render("cube", shadng="flat")):
                try:
                    call()
                except shadelab.Error:
                    pass
        for i in range(50):
            fail(i)
        gc.collect()
        before = rss()
        for i in range(1000):
            fail(i)
        gc.collect()
        print("grew", rss() - before)
        """)
    assert values["grew"] < LOOP_BOUND, values


def test_images_kept_alive_then_dropped_return_their_memory():
    # 40 images of 1024x768 are 90 MiB of pixels (more in RSS: the C++ image buffers are
    # allocated in huge pages); after they are dropped, RSS must come back near where it
    # was (the pool keeps at most a few frames, not every one it ever made).
    values = child("""
        renderer = shadelab.Renderer()
        for _ in range(3):
            renderer.render("sphere:32:64", size=(1024, 768))
        gc.collect()
        before = rss()
        kept = [renderer.render("sphere:32:64", size=(1024, 768), shininess=1 + i)
                for i in range(40)]
        held = rss()
        distinct = len({k.__array_interface__["data"][0] for k in kept})
        del kept
        gc.collect()
        print("held", held - before)
        print("after", rss() - before)
        print("distinct", distinct)
        kept = [shadelab.render("cube", size=(1024, 768)) for i in range(20)]
        held2 = rss()
        del kept
        gc.collect()
        print("after2", rss() - before)
        print("held2", held2 - before)
        """)
    image = 1024 * 768 * 3
    # Each kept image is its own buffer, really held...
    assert values["distinct"] == 40, values
    assert values["held"] > 30 * image, values
    # ...and given back once dropped.
    assert values["after"] < 8 * image, values
    assert values["after2"] < 8 * image, values
