#!/usr/bin/env python3
"""A GLB's frames in three.js against the same poses in Mien's viewport, by silhouette.

Usage: compare_frames.py MIEN MIEN_CLI NODE THREE_DIR CHROMIUM FILE.glb front|side MIN_IOU T1 [T2 ...]

For each time, `mien --open FILE --time T --view VIEW --screenshot --viewport-only` draws the pose in
the workstation's viewport, and three_frames.mjs draws it in three.js with the viewport's camera (the
centre and half diagonal of the scene's bounds as `mien-cli info` reads them) at the viewport's size.
The mesh is what is not the viewport's background colour in Mien's picture, and what is not black in
three.js's; the frames match when the intersection of the two over their union (IoU) is at least
MIN_IOU, and, at a time whose pose moved the outline from the first time's, three.js's frame is nearer
Mien's at that time than Mien's at the first. Prints each time's IoU, and fails below it, or when
either program fails."""
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

mien, cli, node, three_dir, chromium, glb, view, min_iou = sys.argv[1:9]
times = sys.argv[9:]
here = os.path.dirname(os.path.abspath(__file__))
BACKGROUND = (51, 54, 59)  # the viewport's clear colour, 0.20 0.21 0.23


def read_png(path):
    """RGB rows of an 8-bit RGB or RGBA PNG (what Qt and Chromium write)."""
    data = open(path, "rb").read()
    pos, chunks = 8, []
    width = height = 0
    colour = 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                sys.exit("%s: an 8-bit RGB or RGBA PNG is needed" % path)
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + n
    raw = zlib.decompress(b"".join(chunks))
    bpp = 3 if colour == 2 else 4
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[i * bpp:i * bpp + 3]) for i in range(width)])
        prev = line
    return width, height, rows


def mask(rows, is_mesh):
    return [[is_mesh(p) for p in row] for row in rows]


info = json.loads(subprocess.run([cli, "info", "--json", glb], capture_output=True, text=True, check=True).stdout)
lo, hi = info["bounds"]["min"], info["bounds"]["max"]
centre = [(a + b) / 2 for a, b in zip(lo, hi)]
radius = info["bounds"]["diagonal"] / 2
failures = []
with tempfile.TemporaryDirectory() as tmp:
    # Mien's settings in the scratch folder; in the sanitized tree no leak check of `mien`: the GL driver
    # (Mesa) is unloaded at exit holding allocations LeakSanitizer cannot attribute (as tests/widgets do).
    asan = os.environ.get("ASAN_OPTIONS", "")
    env = dict(os.environ, XDG_CONFIG_HOME=tmp, ASAN_OPTIONS=(asan + ":" if asan else "") + "detect_leaks=0")
    for i, t in enumerate(times):
        shot = os.path.join(tmp, "mien_%d.png" % i)
        run = subprocess.run([mien, "--open", glb, "--time", t, "--view", view, "--size", "1000x700", "--screenshot", shot,
                              "--viewport-only"], capture_output=True, text=True, timeout=300, env=env)
        if run.returncode != 0 or not os.path.exists(shot):
            sys.exit("mien failed (%d): %s" % (run.returncode, run.stderr[-2000:]))
        w, h, ours = read_png(shot)
        run = subprocess.run([node, os.path.join(here, "three_frames.mjs"), three_dir, chromium, glb, view, str(w), str(h)] +
                             [repr(c) for c in centre] + [repr(radius), os.path.join(tmp, "three_%d" % i), t],
                             capture_output=True, text=True, timeout=300, env=env)
        if run.returncode != 0:
            sys.exit("three_frames.mjs failed: " + run.stderr[-2000:])
        tw, th, theirs = read_png(os.path.join(tmp, "three_%d_0.png" % i))
        if (tw, th) != (w, h):
            sys.exit("three.js drew %dx%d, Mien %dx%d" % (tw, th, w, h))
        a = mask(ours, lambda p: max(abs(p[k] - BACKGROUND[k]) for k in range(3)) > 6)
        b = mask(theirs, lambda p: sum(p) > 3 * 127)
        both = sum(1 for y in range(h) for x in range(w) if a[y][x] and b[y][x])
        either = sum(1 for y in range(h) for x in range(w) if a[y][x] or b[y][x])
        iou = both / either if either else 0.0
        label = "%s from the %s at %s s" % (os.path.basename(glb), view, t)
        print("%s: silhouette IoU %.4f (%d pixels in Mien, %d in three.js)" % (label, iou, sum(map(sum, a)), sum(map(sum, b))))
        if iou < float(min_iou):
            failures.append("%s: IoU %.4f under %s" % (label, iou, min_iou))
        if i == 0:
            first = a
            continue
        # Where the pose moved the outline (by over 0.5 % of it), three.js's frame must be nearer
        # Mien's frame at that time than Mien's first one: the clip plays, not only the rest shape.
        def differ(p, q):
            return sum(1 for y in range(h) for x in range(w) if p[y][x] != q[y][x])
        moved = differ(a, first)
        if moved > 0.005 * sum(map(sum, a)):
            same, rest = differ(b, a), differ(b, first)
            print("%s: the pose moved %d pixels of the outline; three.js is %d pixels off this frame, %d off the first" %
                  (label, moved, same, rest))
            if same >= rest:
                failures.append("%s: three.js's frame is nearer Mien's first frame than this one" % label)
if failures:
    print("\n".join(failures))
    sys.exit(1)
