"""What the Python tests share: the CLI built beside the package, a helper that runs it, the
meshes and scenes the comparisons use, and a PNG decoder that does not go through shadelab.

CTest sets SHADELAB_CLI (the `shadelab` executable of the same build) and SHADELAB_SOURCE_DIR
(the checkout); run by hand, the tests find both from this file's place in the checkout.
"""

import json
import os
import struct
import subprocess
import zlib
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pytest

SOURCE_DIR = Path(os.environ.get("SHADELAB_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("SHADELAB_CLI", str(SOURCE_DIR / "build" / "release" / "shadelab"))
DATA_DIR = SOURCE_DIR / "tests" / "data"
GALLERY_DIR = SOURCE_DIR / "scenes" / "gallery"
# Debian's glmark2-data, which scripts/setup.sh installs (the bunny of the figures).
BUNNY = Path("/usr/share/glmark2/models/bunny.obj")

# Debian's assimp-testmodels (setup.sh): real-world files of every reader, broken ones too.
ASSIMP_MODELS = Path("/usr/share/assimp/models")

# The meshes the option walk renders: primitives, an OBJ with its materials and an OFF from
# assimp-testmodels, an STL of tests/data (an STL's crease default differs), and the bunny.
# Paths as str, the way most users pass them.
MESHES = [
    "sphere:12:24",
    "torus:1:0.3",
    str(ASSIMP_MODELS / "OBJ" / "spider.obj"),
    str(DATA_DIR / "good" / "cube_binary.stl"),
    str(BUNNY),
    str(ASSIMP_MODELS / "OFF" / "Wuson.off"),
]


class CliRun(NamedTuple):
    code: int
    stdout: bytes
    stderr: str


def run_cli(*args, cwd=None, timeout=120):
    """Runs `shadelab ARGS...` and returns its exit code, standard output and standard error."""
    proc = subprocess.run(
        [CLI, *map(str, args)], cwd=cwd, capture_output=True, timeout=timeout, check=False
    )
    return CliRun(proc.returncode, proc.stdout, proc.stderr.decode("utf-8", "replace"))


def files_of(folder):
    """{relative path: bytes} of every file under folder."""
    found = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            with open(path, "rb") as f:
                found[os.path.relpath(path, folder)] = f.read()
    return found


def report_file(folder):
    """The lines of folder/report.jsonl (a batch's report), as dicts."""
    with open(os.path.join(folder, "report.jsonl"), encoding="utf-8") as f:
        return [json.loads(line) for line in f]


def cli_error_message(stderr):
    """The message of the CLI's `shadelab: error: MESSAGE` line, which the exceptions carry."""
    first = stderr.splitlines()[0] if stderr else ""
    prefix = "shadelab: error: "
    assert first.startswith(prefix), stderr
    return first[len(prefix) :]


@pytest.fixture
def cli_render(tmp_path):
    """render(args, name="cli.png") -> (CliRun, bytes or None): `shadelab render ARGS -o FILE`."""
    counter = [0]

    def render(args, name=None):
        counter[0] += 1
        out = tmp_path / (name or f"cli{counter[0]}.png")
        run = run_cli("render", *args, "-o", out)
        data = out.read_bytes() if run.code == 0 else None
        return run, data

    return render


@pytest.fixture
def save_bytes(tmp_path):
    """save(array, name="py.png", **kw) -> bytes that shadelab.save_image wrote."""
    import shadelab

    counter = [0]

    def save(array, name=None, **kwargs):
        counter[0] += 1
        out = tmp_path / (name or f"py{counter[0]}.png")
        shadelab.save_image(array, str(out), **kwargs)
        return out.read_bytes()

    return save


def decode_png(data):
    """The pixels of an 8-bit RGB or RGBA PNG as a (H, W, C) uint8 array, decoded here with zlib
    (not by shadelab, so a test can check the encoder)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    width, height, depth, colour_type, _, _, interlace = header
    assert depth == 8 and interlace == 0 and colour_type in (2, 6), header
    channels = 3 if colour_type == 2 else 4
    raw = np.frombuffer(zlib.decompress(b"".join(idat)), np.uint8)
    stride = width * channels
    rows = raw.reshape(height, stride + 1)
    out = np.zeros((height, stride), np.int32)
    prev = np.zeros(stride, np.int32)
    for y in range(height):
        kind, line = rows[y, 0], rows[y, 1:].astype(np.int32)
        cur = np.zeros(stride, np.int32)
        if kind in (0, 2):
            cur = (line + (prev if kind == 2 else 0)) & 0xFF
        else:
            # Sub, Average and Paeth depend on the pixel to the left: one pass along the row.
            for x in range(stride):
                a = cur[x - channels] if x >= channels else 0
                b = prev[x]
                c = prev[x - channels] if x >= channels else 0
                if kind == 1:
                    predictor = a
                elif kind == 3:
                    predictor = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[x] = (line[x] + predictor) & 0xFF
        out[y] = cur
        prev = cur
    return out.astype(np.uint8).reshape(height, width, channels)


def write_grid_stl(path, n):
    """Writes a binary STL of a rippled n x n grid of quads (2 n^2 triangles): a mesh as large as
    a test needs, made in a fraction of a second."""
    xs = np.linspace(-1, 1, n + 1, dtype=np.float32)
    x, y = np.meshgrid(xs, xs)
    z = (0.1 * np.sin(5 * x) * np.cos(5 * y)).astype(np.float32)
    p = np.stack([x, y, z], axis=-1)
    a, b, c, d = p[:-1, :-1], p[:-1, 1:], p[1:, 1:], p[1:, :-1]
    triangles = np.concatenate([np.stack([a, b, c], -2), np.stack([a, c, d], -2)])
    records = np.zeros(2 * n * n, dtype=[("normal", "<f4", 3), ("v", "<f4", (3, 3)),
                                         ("attributes", "<u2")])
    records["v"] = triangles.reshape(-1, 3, 3)
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + np.uint32(len(records)).tobytes())
        records.tofile(f)
