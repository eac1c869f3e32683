# The README picture docs/images/bunny_depth.png: a colour image beside its depth image (near
# light, far dark), from `shadelab render ... --depth D.npy -o C.png`:
#   /usr/bin/python3 tools/depth_figure.py C.png D.npy docs/images/bunny_depth.png
import struct, sys, zlib
import numpy as np

def read_png_rgb(path):
    data = open(path, "rb").read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 3
    rows, above = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        assert f == 2, "the writer uses the Up filter"
        for i in range(stride):
            line[i] = (line[i] + above[i]) & 255
        rows.append(bytes(line))
        above = line
    return np.frombuffer(b"".join(rows), np.uint8).reshape(height, width, 3)

def write_png_rgb(path, image):
    h, w, _ = image.shape
    raw = b"".join(b"\0" + image[y].tobytes() for y in range(h))
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)

colour = read_png_rgb(sys.argv[1])
depth = np.load(sys.argv[2])
mask = np.isfinite(depth)
near, far = depth[mask].min(), depth[mask].max()
grey = np.zeros(depth.shape, np.uint8)
grey[mask] = np.round(255 - (depth[mask] - near) / (far - near) * 200).astype(np.uint8)
side = np.repeat(grey[:, :, None], 3, axis=2)
write_png_rgb(sys.argv[3], np.concatenate([colour, side], axis=1))
