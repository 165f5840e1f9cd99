#!/usr/bin/env python3
"""make_png8.py OUT.png - writes a 4 x 4 8-bit greyscale PNG (a valid PNG of the wrong depth
for an elevation model, which must be 16-bit greyscale). Made tests/cli/bad/dem_8bit.png."""
import struct
import sys
import zlib


def chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data +
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


w = h = 4
raw = b"".join(b"\x00" + bytes(16 * (x + y) for x in range(w)) for y in range(h))
png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
       chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))
with open(sys.argv[1], "wb") as f:
    f.write(png)
