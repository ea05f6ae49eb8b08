#!/usr/bin/env python3
"""Checks that a browser screenshot of an SVG drew something (for .ci/compare.sh).

usage: check_png_ink.py SCREENSHOT.png

Decodes the PNG itself (8-bit RGB or RGBA, no interlace; no imaging library
needed), counts the pixels that are not near-white and fails (exit non-zero,
an AssertionError) when the file is not a PNG or 5 % or less of the picture
is drawn.
"""
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "no PNG screenshot"
# decode the PNG (8-bit RGB/RGBA, no interlace) and count non-white pixels
pos, idat, w, h, ch = 8, b"", 0, 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    chunk = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, colour = struct.unpack(">IIBB", chunk[:10])
        ch = {2: 3, 6: 4}[colour]
        assert depth == 8
    elif kind == b"IDAT":
        idat += chunk
    pos += 12 + n
raw, stride = zlib.decompress(idat), w * ch
prev, ink = bytearray(stride), 0
for y in range(h):
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = line[i - ch] if i >= ch else 0
        b, c = prev[i], prev[i - ch] if i >= ch else 0
        if f == 1: line[i] = (line[i] + a) & 255
        elif f == 2: line[i] = (line[i] + b) & 255
        elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    ink += sum(1 for x in range(0, stride, ch) if min(line[x:x + 3]) < 200)
    prev = line
frac = ink / (w * h)
print(f"render: {w}x{h} screenshot, {100 * frac:.1f}% of pixels drawn")
assert frac > 0.05, "the SVG rendered (nearly) empty"
