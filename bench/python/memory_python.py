"""Issue 21's memory target: render the bunny 1,000 times in a loop from Python and report how
much the process's resident memory grew, after warm-up frames. Both ways a user loops: a kept
shadelab.Renderer, and shadelab.render() called afresh. Prints one JSON line per way.

  memory_python.py [--frames N] [--warmup W] [--size WxH]"""

import ctypes
import gc
import json
import os
import re
import resource
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import shadelab

import scene

PAGE = os.sysconf("SC_PAGE_SIZE")


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE


def _libc():
    try:
        libc = ctypes.CDLL("libc.so.6")
        libc.open_memstream.restype = ctypes.c_void_p
        libc.open_memstream.argtypes = [ctypes.POINTER(ctypes.c_char_p),
                                        ctypes.POINTER(ctypes.c_size_t)]
        libc.malloc_info.argtypes = [ctypes.c_int, ctypes.c_void_p]
        libc.fclose.argtypes = [ctypes.c_void_p]
        libc.free.argtypes = [ctypes.c_void_p]
        return libc
    except (OSError, AttributeError):
        return None


LIBC = _libc()


def live_heap_bytes():
    """Bytes malloc has handed out and not had back, over all of glibc's arenas (the render
    threads' too), from malloc_info's totals: what a leak grows, unlike the resident size, which
    also holds freed memory the allocator keeps. None without glibc."""
    if LIBC is None:
        return None
    buf, size = ctypes.c_char_p(), ctypes.c_size_t()
    fp = LIBC.open_memstream(ctypes.byref(buf), ctypes.byref(size))
    LIBC.malloc_info(0, fp)
    LIBC.fclose(fp)
    xml = ctypes.string_at(buf, size.value).decode()
    LIBC.free(buf)
    totals = xml[xml.rindex("</heap>"):]

    def get(tag, kind):
        return int(re.search(rf'<{tag} type="{kind}"[^>]*size="(\d+)"', totals).group(1))

    return (get("system", "current") - get("total", "fast") - get("total", "rest") +
            get("total", "mmap"))


def maxrss_kib():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def measure(name, draw, frames, warmup):
    """Resident size every tenth of the loop: a leak grows it steadily, while the allocator's
    high-water mark settles early; the second half's growth tells them apart."""
    for _ in range(warmup):
        draw()
    gc.collect()
    rss0, max0, objects0 = rss_bytes(), maxrss_kib(), len(gc.get_objects())
    live0 = live_heap_bytes()
    samples = []
    start = time.perf_counter()
    for i in range(frames):
        draw()
        if (i + 1) % max(1, frames // 10) == 0:
            samples.append(rss_bytes())
    seconds = time.perf_counter() - start
    gc.collect()
    rss1, max1, objects1 = rss_bytes(), maxrss_kib(), len(gc.get_objects())
    live1 = live_heap_bytes()
    half = samples[len(samples) // 2 - 1] if len(samples) >= 2 else rss0
    print(json.dumps(dict(way=name, frames=frames, warmup=warmup, seconds=round(seconds, 2),
                          rss_before_kib=rss0 // 1024, rss_after_kib=rss1 // 1024,
                          rss_growth_kib=(rss1 - rss0) // 1024,
                          second_half_growth_kib=(rss1 - half) // 1024,
                          rss_samples_kib=[(x - rss0) // 1024 for x in samples],
                          maxrss_before_kib=max0, maxrss_after_kib=max1,
                          maxrss_growth_kib=max1 - max0,
                          gc_objects_growth=objects1 - objects0,
                          live_heap_growth_bytes=None if live0 is None else live1 - live0)),
          flush=True)


def main(argv):
    frames, warmup, size = 1000, 20, (scene.WIDTH, scene.HEIGHT)
    it = iter(argv)
    for a in it:
        if a == "--frames":
            frames = int(next(it))
        elif a == "--warmup":
            warmup = int(next(it))
        elif a == "--size":
            size = tuple(int(x) for x in next(it).split("x"))
        else:
            raise SystemExit(f"unexpected argument {a!r}")
    options = scene.python_options(*size)
    mesh = shadelab.load_mesh(scene.BUNNY)
    renderer = shadelab.Renderer()
    measure("Renderer.render(mesh)", lambda: renderer.render(mesh, **options), frames, warmup)
    measure("Renderer.render(path)", lambda: renderer.render(scene.BUNNY, **options), frames,
            warmup)
    measure("shadelab.render(mesh)", lambda: shadelab.render(mesh, **options), frames, warmup)


if __name__ == "__main__":
    main(sys.argv[1:])
