#!/usr/bin/python3
"""Exit 0 when two PNG files (8-bit grey, RGB or RGBA, not interlaced) hold the same pixels.

compare.sh asks this when the bytes differ: the PNG encoder's bytes changed once (its igzip
workaround, 0943f4a) while the pixels did not, and an identity check is about pixels.
"""
import struct
import sys
import zlib


def pixels(path):
    data = open(path, "rb").read()
    at, idat, header = 8, b"", None
    while at < len(data):
        (size,) = struct.unpack(">I", data[at:at + 4])
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + size]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + size
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or interlace or colour not in (0, 2, 6):
        sys.exit(f"{path}: only 8-bit, non-interlaced grey, RGB or RGBA PNG is read here")
    channels = {0: 1, 2: 3, 6: 4}[colour]
    stride = width * channels
    raw = zlib.decompress(idat)
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            left = row[x - channels] if x >= channels else 0
            up = previous[x]
            corner = previous[x - channels] if x >= channels else 0
            if kind == 1:
                row[x] = (row[x] + left) & 255
            elif kind == 2:
                row[x] = (row[x] + up) & 255
            elif kind == 3:
                row[x] = (row[x] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                row[x] = (row[x] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(bytes(row))
        previous = row
    return header[:4], b"".join(rows)


sys.exit(0 if pixels(sys.argv[1]) == pixels(sys.argv[2]) else 1)
