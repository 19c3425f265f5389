#!/usr/bin/env python3
"""Writes the large requests of the scale figures into a folder, the same
files for the same seed:

- warehouse-1024-256.json: 1024x1024, rows of 1-wide racks separated by 1-
  or 2-wide aisles, 3-wide cross aisles every 38-42 columns, an open staging
  band at the top and the bottom (about 800k free cells), 256 robots.
- open-2048-1024.json: 2048x2048 with a few random rectangular obstacles
  that never touch each other or the border (so every free cell is
  reachable), 1024 robots.

Robots start at distinct seeded random free cells. The files hold 1M and
4M cells (1 and 4 MB): they are made on demand, never committed.

    bench/make_large.py build/large            # both
    bench/make_large.py build/large --only warehouse-1024-256 --seed 2
"""
import argparse
import json
import os
import random
import sys

FREE, BLOCKED = ord("."), ord("#")
STAGING_ROWS = 186
CROSS_AISLE_COLS = 3
CROSS_AISLE_EVERY = (38, 42)
RECTANGLES = 60
RECTANGLE_SIDE = (16, 160)


def blank(rows, cols):
    return [bytearray([FREE]) * cols for _ in range(rows)]


def cross_aisle_columns(cols, rng):
    """The columns of cross aisles: one at each edge and one every 38-42 columns."""
    aisle = set(range(CROSS_AISLE_COLS)) | set(range(cols - CROSS_AISLE_COLS, cols))
    col = CROSS_AISLE_COLS + rng.randint(*CROSS_AISLE_EVERY)
    while col < cols - CROSS_AISLE_COLS:
        aisle.update(range(col, col + CROSS_AISLE_COLS))
        col += CROSS_AISLE_COLS + rng.randint(*CROSS_AISLE_EVERY)
    return aisle


def warehouse_grid(rows, cols, rng, staging_rows=STAGING_ROWS):
    grid = blank(rows, cols)
    aisle_cols = cross_aisle_columns(cols, rng)
    rack = bytearray(FREE if c in aisle_cols else BLOCKED for c in range(cols))
    row = staging_rows + rng.randint(1, 2)
    while row < rows - staging_rows:
        grid[row][:] = rack
        row += 1 + rng.randint(1, 2)
    return grid


def apart(a, b):
    """True when rectangles (row, col, height, width) leave a free cell between them, corners too."""
    return (a[0] + a[2] < b[0] or b[0] + b[2] < a[0]) or (a[1] + a[3] < b[1] or b[1] + b[3] < a[1])


def open_grid(rows, cols, rng, rectangles=RECTANGLES, side=RECTANGLE_SIDE):
    """Rectangles kept one cell apart and off the border, so the free cells stay one component."""
    grid = blank(rows, cols)
    placed = []
    for _ in range(rectangles * 20):
        if len(placed) == rectangles:
            break
        h, w = rng.randint(*side), rng.randint(*side)
        r, c = rng.randint(1, rows - h - 1), rng.randint(1, cols - w - 1)
        if all(apart((r, c, h, w), p) for p in placed):
            placed.append((r, c, h, w))
    for r, c, h, w in placed:
        for row in grid[r:r + h]:
            row[c:c + w] = bytes([BLOCKED]) * w
    return grid


def seeded_starts(grid, count, rng):
    rows, cols = len(grid), len(grid[0])
    starts = set()
    while len(starts) < count:
        r, c = rng.randrange(rows), rng.randrange(cols)
        if grid[r][c] == FREE:
            starts.add((r, c))
    return sorted(starts)


def request(grid, robots, rng):
    return {
        "map": {"rows": len(grid), "cols": len(grid[0]), "cells": [row.decode() for row in grid]},
        "robots": [{"id": "r%d" % (i + 1), "start": [r, c]}
                   for i, (r, c) in enumerate(seeded_starts(grid, robots, rng))],
    }


LARGE = {
    "warehouse-1024-256": lambda rng: request(warehouse_grid(1024, 1024, rng), 256, rng),
    "open-2048-1024": lambda rng: request(open_grid(2048, 2048, rng), 1024, rng),
}


def free_cells(req):
    return sum(row.count(".") for row in req["map"]["cells"])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--only", choices=sorted(LARGE), action="append", help="make only this one (repeatable)")
    args = parser.parse_args()
    os.makedirs(args.folder, exist_ok=True)
    for name in args.only or LARGE:
        req = LARGE[name](random.Random("%s/%d" % (name, args.seed)))
        path = os.path.join(args.folder, name + ".json")
        with open(path, "w") as f:
            json.dump(req, f, separators=(",", ":"))
        print("%s: %dx%d, %d free cells, %d robots" % (path, req["map"]["rows"], req["map"]["cols"],
                                                        free_cells(req), len(req["robots"])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
