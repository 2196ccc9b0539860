#!/usr/bin/env python3
"""png_check.py FILE [--colour]: exit 0 when FILE is a PNG screenshot with
content.

Decodes the PNG with the standard library only (zlib, no imaging package)
and requires that at least 2 % of the pixels are not background-white and
that the image has at least 8 distinct colours: a blank or failed render
has neither.  With --colour it also requires colour: saturated pixels
(max - min channel above 80) in at least two hue sixths (the figures'
vermillion, blue and green lines), 20 sampled pixels each.  Prints what it
measured."""
import struct
import sys
import zlib


def pixels(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise ValueError("unsupported PNG layout")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    previous = bytearray(stride)
    rows = []
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                pred = left if pa <= pb and pa <= pc else up if pb <= pc else corner
                line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def main():
    width, height, channels, rows = pixels(sys.argv[1])
    inked, colours, total = 0, set(), 0
    hues = [0] * 6
    for row in rows[::2]:
        for x in range(0, width * channels, channels * 2):
            rgb = row[x:x + 3]
            total += 1
            colours.add(rgb)
            if rgb != b"\xff\xff\xff":
                inked += 1
            r, g, b = rgb
            top, low = max(rgb), min(rgb)
            if top - low > 80:
                if top == r:
                    h = ((g - b) / (top - low)) % 6
                elif top == g:
                    h = (b - r) / (top - low) + 2
                else:
                    h = (r - g) / (top - low) + 4
                hues[int(h) % 6] += 1
    share = inked / max(total, 1)
    coloured = sum(1 for n in hues if n >= 20)
    print(f"{width}x{height} pixels, {share:.1%} not white, {len(colours)} colours, "
          f"saturated pixels in {coloured} hue sixths {hues}")
    ok = share >= 0.02 and len(colours) >= 8
    if "--colour" in sys.argv[2:]:
        ok = ok and coloured >= 2
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
