#!/usr/bin/env python3
"""Writes variants of the real requests into a folder: the same maps with
other robot counts, other starts, and with a fifth of their free cells
blocked at random. The quality targets hold over real maps the repository
does not have; these variants are the nearest stand-in that can be made
here, so a change is judged on more than the files it was tuned on.

For every request given and every robot count K of --robots that leaves at
least --min-cells cells a robot:
- NAME-kK-sS.json: the map as it is, K robots at seeded random free cells;
- NAME-holed-kK-sS.json: a fifth of the free cells blocked at random
  (seeded), then every cell outside the largest 4-connected region blocked
  as well, so every cell left is reachable, and K robots on it.

    bench/make_variants.py build/variants ../shared/bench/real/*.json
    bench/make_variants.py build/variants --robots 16,64 --seed 3 FILE...

The files are made on demand, never committed.
"""
import argparse
import collections
import json
import os
import random
import sys

HOLED_SHARE = 0.2


def free_cells(cells):
    return [(r, c) for r, row in enumerate(cells) for c, ch in enumerate(row) if ch == "."]


def largest_region(cells):
    """The free cells of the largest 4-connected region."""
    free = set(free_cells(cells))
    best = set()
    while free:
        seed = free.pop()
        region, queue = {seed}, collections.deque([seed])
        while queue:
            r, c = queue.popleft()
            for nxt in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
                if nxt in free:
                    free.discard(nxt)
                    region.add(nxt)
                    queue.append(nxt)
        if len(region) > len(best):
            best = region
    return best


def only(cells, keep):
    return ["".join("." if (r, c) in keep else "#" for c in range(len(row))) for r, row in enumerate(cells)]


def holed(cells, rng):
    free = free_cells(cells)
    blocked = set(rng.sample(free, int(len(free) * HOLED_SHARE)))
    kept = only(cells, set(free) - blocked)
    return only(kept, largest_region(kept))


def request_of(original, cells, robots, rng):
    starts = rng.sample(free_cells(cells), robots)
    request = {
        "map": {"rows": len(cells), "cols": len(cells[0]), "cells": cells},
        "robots": [{"id": f"r{i + 1}", "start": [r, c]} for i, (r, c) in enumerate(starts)],
    }
    if "options" in original:
        request["options"] = original["options"]
    return request


def write(folder, name, request):
    with open(os.path.join(folder, name + ".json"), "w") as f:
        json.dump(request, f)
    print(name, len(request["robots"]), "robots", sum(row.count(".") for row in request["map"]["cells"]), "cells")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder")
    parser.add_argument("requests", nargs="+")
    parser.add_argument("--robots", default="8,32,64,100", help="robot counts, comma-separated")
    parser.add_argument("--min-cells", type=int, default=40, help="fewest free cells a robot")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    os.makedirs(args.folder, exist_ok=True)
    counts = [int(k) for k in args.robots.split(",")]
    for path in args.requests:
        with open(path) as f:
            original = json.load(f)
        if "cells" not in original.get("map", {}):
            print(f"{path}: not a grid map of cells, skipped", file=sys.stderr)
            continue
        name = os.path.splitext(os.path.basename(path))[0].rsplit("-k", 1)[0]
        rng = random.Random(f"{name}/{args.seed}")
        maps = {"": original["map"]["cells"], "-holed": holed(original["map"]["cells"], rng)}
        for suffix, cells in maps.items():
            for k in counts:
                if sum(row.count(".") for row in cells) < k * args.min_cells:
                    continue
                write(args.folder, f"{name}{suffix}-k{k}-s{args.seed}", request_of(original, cells, k, rng))
    return 0


if __name__ == "__main__":
    sys.exit(main())
