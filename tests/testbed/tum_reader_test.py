#!/usr/bin/env python3
"""An independent reader of a `splintr-sim export --format tum-rgbd` directory (issue 19).

Reads the TUM RGB-D benchmark's files with its own code (the Python standard library only:
struct and zlib for the PNGs) and checks what a TUM tool relies on: rgb.txt, depth.txt and
groundtruth.txt have TUM's three '#' header lines and sorted timestamps, every listed file
exists, rgb PNGs are 8-bit colour and depth PNGs 16-bit grey of the same size, depth values
are metres x 5000 within the depth camera's range, quaternions are unit with qw >= 0, and
associations.txt pairs entries that rgb.txt and depth.txt list.

usage: tum_reader_test.py EXPORT_DIR
"""
import math
import os
import struct
import sys
import zlib

DEPTH_FACTOR = 5000.0  # TUM: depth PNG units per metre
MAX_DEPTH_M = 6.0      # the Kinect's 4.5 m range seen from the webcam's mount, with margin


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def read_list(path, columns):
    """TUM list: '#' header lines, then `columns` fields per line."""
    with open(path) as f:
        lines = f.read().splitlines()
    header = [l for l in lines if l.startswith("#")]
    rows = [l.split() for l in lines if l and not l.startswith("#")]
    for r in rows:
        if len(r) != columns:
            fail("%s: %d fields in %r, want %d" % (path, len(r), r, columns))
    return header, rows


def png(path):
    """(width, height, bit_depth, colour_type, rows of samples) of a non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = ihdr
    if interlace:
        fail(path + ": interlaced")
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    bpp = channels * depth // 8
    stride = width * bpp
    raw = zlib.decompress(idat)
    if len(raw) != height * (stride + 1):
        fail("%s: %d bytes of image data, want %d" % (path, len(raw), height * (stride + 1)))
    # Undo the scanline filters (PNG spec §9).
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
            elif kind != 0:
                fail("%s: filter %d" % (path, kind))
        rows.append(bytes(line))
        prev = line
    return width, height, depth, colour, rows


def main(root):
    lists = {}
    for name, what in (("rgb.txt", "color images"), ("depth.txt", "depth maps")):
        header, rows = read_list(os.path.join(root, name), 2)
        if len(header) != 3 or header[0] != "# " + what or header[2] != "# timestamp filename":
            fail("%s: header %r" % (name, header))
        lists[name] = rows
    header, truth = read_list(os.path.join(root, "groundtruth.txt"), 8)
    if len(header) != 3 or header[0] != "# ground truth trajectory" or header[2] != "# timestamp tx ty tz qx qy qz qw":
        fail("groundtruth.txt: header %r" % header)
    _, assoc = read_list(os.path.join(root, "associations.txt"), 4)
    if not lists["rgb.txt"]:
        fail("rgb.txt lists no frames")

    # Sorted timestamps, every listed file present.
    for name, rows in list(lists.items()) + [("groundtruth.txt", truth)]:
        ts = [float(r[0]) for r in rows]
        if ts != sorted(ts) or len(set(ts)) != len(ts):
            fail(name + ": timestamps not strictly increasing")
    for name in ("rgb.txt", "depth.txt"):
        for ts, f in lists[name]:
            if not os.path.isfile(os.path.join(root, f)):
                fail("%s lists %s, which does not exist" % (name, f))

    # Unit quaternions, qw >= 0.
    for r in truth:
        q = [float(x) for x in r[4:8]]
        if abs(math.sqrt(sum(x * x for x in q)) - 1.0) > 1e-6 or q[3] < 0:
            fail("groundtruth.txt: quaternion %r at %s" % (q, r[0]))

    # Associations pair listed entries, one per rgb frame.
    rgb = {ts: f for ts, f in lists["rgb.txt"]}
    depth = {ts: f for ts, f in lists["depth.txt"]}
    for ts_rgb, f_rgb, ts_depth, f_depth in assoc:
        if rgb.get(ts_rgb) != f_rgb or depth.get(ts_depth) != f_depth:
            fail("associations.txt: %s %s %s %s not in rgb.txt / depth.txt" % (ts_rgb, f_rgb, ts_depth, f_depth))
    if len(assoc) != len(rgb):
        fail("associations.txt: %d pairs for %d rgb frames" % (len(assoc), len(rgb)))

    # Images: 8-bit colour rgb, 16-bit grey depth of the same size, depths in range. Every
    # depth image is read whole; the first few rgb ones.
    valid = 0
    for k, (ts_rgb, f_rgb, ts_depth, f_depth) in enumerate(assoc):
        if k < 2:
            w, h, bits, colour, _ = png(os.path.join(root, f_rgb))
            if bits != 8 or colour not in (2, 6):
                fail("%s: %d-bit colour type %d, want 8-bit RGB" % (f_rgb, bits, colour))
        dw, dh, bits, colour, rows = png(os.path.join(root, f_depth))
        if bits != 16 or colour != 0:
            fail("%s: %d-bit colour type %d, want 16-bit grey" % (f_depth, bits, colour))
        if (dw, dh) != (w, h):
            fail("%s: %dx%d, the rgb frames are %dx%d" % (f_depth, dw, dh, w, h))
        values = [v for row in rows for v in struct.unpack(">%dH" % dw, row)]
        nonzero = [v for v in values if v]
        if nonzero and max(nonzero) / DEPTH_FACTOR > MAX_DEPTH_M:
            fail("%s: depth %.3f m beyond %.1f m" % (f_depth, max(nonzero) / DEPTH_FACTOR, MAX_DEPTH_M))
        valid += len(nonzero)
    if valid == 0:
        fail("no depth image holds a valid depth")
    print("ok: %d frames, %d valid depth pixels" % (len(assoc), valid))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    main(sys.argv[1])
