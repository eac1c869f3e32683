"""The one scene every side of the Python benchmark draws, and the helpers they share.

The bunny of glmark2-data (as bench/whole_process.sh and shadelab_compare use) at 1920x1080,
with bench/ab.sh's explicit camera (so that a change of Shadelab's automatic framing does not
change what is timed) and one white point light where Shadelab puts its default light for that
camera (renderer.cpp's defaultLight: above and right of the eye, 0.3 of the eye's distance).
Shadelab's own material defaults (k_a 0.1, k_d 0.7, k_s 0.5, n 32, white, I_a 1) are written
out so that the competitors' shaders can use the same numbers.
"""

import math
import os
import struct
import zlib

BUNNY = os.environ.get("SHADELAB_BENCH_BUNNY", "/usr/share/glmark2/models/bunny.obj")
WIDTH, HEIGHT = 1920, 1080
EYE = (0.69, 0.97, 2.77)
TARGET = (0.0, 0.0, 0.0)
UP = (0.0, 1.0, 0.0)
FOV_DEG = 45.0
NEAR, FAR = 1.35, 4.65
KA, KD, KS, SHININESS = 0.1, 0.7, 0.5, 32.0
AMBIENT = 1.0


def _sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _normalize(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def camera_basis():
    """(right, up, forward) unit vectors of the camera, as camera.cpp builds them."""
    forward = _normalize(_sub(TARGET, EYE))
    right = _normalize(_cross(forward, UP))
    up = _cross(right, forward)
    return right, up, forward


def light_position():
    right, up, _ = camera_basis()
    distance = math.sqrt(sum(x * x for x in _sub(TARGET, EYE)))
    return tuple(round(e + (r + u) * 0.3 * distance, 4) for e, r, u in zip(EYE, right, up))


LIGHT = light_position()


def _csv(v):
    return ",".join(repr(float(x)) for x in v)


def cli_args(width=WIDTH, height=HEIGHT):
    """The `shadelab render` / `shadelab bench` flags of the scene (after the mesh path)."""
    return ["--size", f"{width}x{height}", "--eye", _csv(EYE), "--target", _csv(TARGET),
            "--near", repr(NEAR), "--far", repr(FAR), "--cull", "back", "--shading", "phong",
            "--light", "position=" + _csv(LIGHT)]


def python_options(width=WIDTH, height=HEIGHT):
    """The same scene as keyword arguments of shadelab.render, in natural Python values."""
    return dict(size=(width, height), eye=EYE, target=TARGET, near=NEAR, far=FAR, cull="back",
                shading="phong", light={"position": LIGHT})


def write_png(path, rgb, width, height):
    """A plain PNG writer (zlib, filter 0) for the sides that have none of their own: Debian's
    python3 has no PIL here. rgb: bytes of height rows of width RGB8 pixels, top row first."""
    stride = width * 3
    raw = b"".join(b"\x00" + rgb[y * stride:(y + 1) * stride] for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def median(values):
    s = sorted(values)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def load_obj_numpy(path):
    """The bunny's positions (V, 3) float32 and faces (F, 3) uint32 read with NumPy, for the sides
    without an OBJ reader of their own (moderngl). Positions and triangular faces only, which is
    what the bunny holds; a face corner "i/t/n" keeps its position index."""
    import numpy as np

    with open(path, "r") as f:
        lines = f.read().splitlines()
    v = " ".join(l[2:] for l in lines if l.startswith("v "))
    fs = " ".join(l[2:] for l in lines if l.startswith("f "))
    if "/" in fs:
        fs = " ".join(w.split("/")[0] for w in fs.split())
    vertices = np.array(v.split(), dtype=np.float32).reshape(-1, 3)
    faces = np.array(fs.split(), dtype=np.int64).reshape(-1, 3) - 1
    return vertices, faces.astype(np.uint32)


def vertex_normals_numpy(vertices, faces):
    """Area-weighted vertex normals (the sum of the faces' cross products, normalised)."""
    import numpy as np

    a, b, c = (vertices[faces[:, i]] for i in range(3))
    fn = np.cross(b - a, c - a)
    n = np.zeros_like(vertices)
    for i in range(3):
        for k in range(3):
            n[:, k] += np.bincount(faces[:, i], weights=fn[:, k], minlength=len(vertices))
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-20)
    return n.astype(np.float32)


def view_matrix():
    """World to eye (OpenGL: x right, y up, looking down -z), 4x4 row-major NumPy array."""
    import numpy as np

    right, up, forward = camera_basis()
    m = np.identity(4)
    m[0, :3], m[1, :3], m[2, :3] = right, up, [-x for x in forward]
    m[:3, 3] = -m[:3, :3] @ np.array(EYE)
    return m


def projection_matrix(width=WIDTH, height=HEIGHT):
    """OpenGL's perspective projection for FOV_DEG vertically, NEAR and FAR, row-major."""
    import numpy as np

    f = 1.0 / math.tan(math.radians(FOV_DEG) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f * height / width, f
    m[2, 2], m[2, 3] = (FAR + NEAR) / (NEAR - FAR), 2 * FAR * NEAR / (NEAR - FAR)
    m[3, 2] = -1.0
    return m


def frame_loop(draw, frames, warmup):
    """Runs draw() warmup times untimed, then frames times; returns the frame times in ms."""
    import time

    for _ in range(warmup):
        draw()
    times = []
    for _ in range(frames):
        t = time.perf_counter()
        draw()
        times.append((time.perf_counter() - t) * 1e3)
    return times


class JobArguments:
    out = ""
    frames = 0
    warmup = 3
    width, height = WIDTH, HEIGHT


def job_arguments(argv):
    """OUT.png [--frames N] [--warmup W] [--size WxH]: every job saves OUT.png; with --frames it
    then times N frames in-process after W warm-up frames and prints one JSON line. Parsed by
    hand: importing argparse would add its own milliseconds to every timed process."""
    args = JobArguments()
    it = iter(argv)
    for a in it:
        if a == "--frames":
            args.frames = int(next(it))
        elif a == "--warmup":
            args.warmup = int(next(it))
        elif a == "--size":
            args.width, args.height = (int(x) for x in next(it).split("x"))
        elif a.startswith("-") or args.out:
            raise SystemExit(f"unexpected argument {a!r}")
        else:
            args.out = a
    if not args.out:
        raise SystemExit("usage: job OUT.png [--frames N] [--warmup W] [--size WxH]")
    return args


def print_frames(times, **extra):
    import json

    print(json.dumps(dict(frames=len(times), median_ms=round(median(times), 3),
                          min_ms=round(min(times), 3), max_ms=round(max(times), 3), **extra)))
