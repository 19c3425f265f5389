#!/usr/bin/env python3
"""What the shapes of a plan's sub-areas let a sweep spend on turns, to read its turns against.

A boustrophedon that sweeps a sub-area along columns covers each of its
maximal column runs (inside the sub-area) with one straight piece and turns
twice between one piece and the next: 2 * (runs - 1) turns if every piece
could be joined to the next by one sideways step. Along rows the same with
row runs. The smaller of the two is what a one-way sweep of that shape
would spend with perfect joins. It is an estimate, not a bound: a path may
mix both ways, and obstacles and ragged borders make joins cost more. What
it tells is how far a plan's turns are the shapes' doing rather than the
paths': a plan far above it has paths to mend, a plan near it needs other
shapes.

With --strips, the same for requests, on the shapes that suit a sweep
best whatever the starts: the map cut into as many strips of whole columns
(or rows) as it has robots, each with about the same number of free cells,
each swept along its length. With --between-starts, on strips that respect
the starts: the map cut straight across, between two starts, where the
cells on either side best match the robots on either side, and each part
again until every part holds one start (the parts' sizes are printed, as
the starts may allow no even split).

usage: bench/sweep_turns.py RESPONSE.json...   (responses of POST /v1/plans or gridsweep plan)
       bench/sweep_turns.py --strips|--between-starts REQUEST.json...   (requests with a map.cells grid)
"""

import json
import sys


def sweep_estimate(cells):
    """2 * (fewest runs - 1) over column runs and row runs of a set of (row, col) cells."""
    cells = set(cells)
    column_runs = sum(1 for (r, c) in cells if (r - 1, c) not in cells)
    row_runs = sum(1 for (r, c) in cells if (r, c - 1) not in cells)
    return 2 * (min(column_runs, row_runs) - 1) if cells else 0


def figures(response):
    """(free cells, turns, sweep estimate) summed over the robots."""
    turns = estimate = 0
    for robot in response["robots"]:
        turns += robot["turns"]
        estimate += sweep_estimate(tuple(cell) for cell in robot["path"])
    return response["metrics"]["free_cells"], turns, estimate


def strips(rows, count):
    """Sweep estimate of `count` strips of whole columns or whole rows, whichever is less."""
    free = [(r, c) for r, line in enumerate(rows) for c, x in enumerate(line) if x == "."]
    best = None
    for axis in (0, 1):  # 0: strips of whole rows, 1: of whole columns
        lines = {}
        for cell in free:
            lines.setdefault(cell[axis], []).append(cell)
        estimate, strip, taken, made = 0, [], 0, 0
        for key in sorted(lines):
            strip += lines[key]
            taken += len(lines[key])
            # Close the strip once it holds its share of the cells so far.
            if made < count - 1 and taken >= len(free) * (made + 1) / count:
                estimate += sweep_estimate(strip)
                strip, made = [], made + 1
        estimate += sweep_estimate(strip)
        best = estimate if best is None else min(best, estimate)
    return len(free), best


def cut_between_starts(cells, starts, parts):
    """Splits `cells` among `starts` ((robot, cell) pairs) by straight cuts into `parts`."""
    if len(starts) == 1:
        parts[starts[0][0]] = cells
        return
    best = None  # (miss, axis, starts on the low side, cut)
    for axis in (0, 1):
        ordered = sorted(starts, key=lambda s: s[1][axis])
        for low in range(1, len(starts)):
            share = len(cells) * low / len(starts)
            for cut in range(ordered[low - 1][1][axis] + 1, ordered[low][1][axis] + 1):
                miss = abs(sum(1 for c in cells if c[axis] < cut) - share)
                if best is None or miss < best[0]:
                    best = (miss, axis, low, cut, ordered)
    _, axis, low, cut, ordered = best
    cut_between_starts([c for c in cells if c[axis] < cut], ordered[:low], parts)
    cut_between_starts([c for c in cells if c[axis] >= cut], ordered[low:], parts)


def between_starts(rows, starts):
    """(free cells, sweep estimate, part sizes) of the cut between the starts."""
    free = [(r, c) for r, line in enumerate(rows) for c, x in enumerate(line) if x == "."]
    parts = {}
    cut_between_starts(free, list(enumerate(tuple(s) for s in starts)), parts)
    ordered = [parts[k] for k in range(len(starts))]
    return len(free), sum(sweep_estimate(p) for p in ordered), [len(p) for p in ordered]


def main_requests(mode, paths):
    print(f"{'request':32} {'free':>6} {'robots':>6} {'sweep':>6} {'sweep/cell':>10}")
    for path in paths:
        with open(path, encoding="utf-8") as f:
            request = json.load(f)
        rows, starts = request["map"]["cells"], [robot["start"] for robot in request["robots"]]
        sizes = ""
        if mode == "--strips":
            free, estimate = strips(rows, len(starts))
        else:
            free, estimate, parts = between_starts(rows, starts)
            sizes = "  parts " + " ".join(str(p) for p in parts)
        name = path.rsplit("/", 1)[-1].removesuffix(".json")
        print(f"{name:32} {free:6d} {len(starts):6d} {estimate:6d} {estimate / free:10.3f}{sizes}")
    return 0


def main(paths):
    if not paths:
        print("\n".join(__doc__.strip().splitlines()[-2:]), file=sys.stderr)
        return 2
    if paths[0] in ("--strips", "--between-starts"):
        return main_requests(paths[0], paths[1:])
    print(f"{'response':32} {'free':>6} {'turns':>6} {'sweep':>6} {'turns/cell':>10} {'sweep/cell':>10}")
    for path in paths:
        with open(path, encoding="utf-8") as f:
            free, turns, estimate = figures(json.load(f))
        name = path.rsplit("/", 1)[-1].removesuffix(".json")
        print(f"{name:32} {free:6d} {turns:6d} {estimate:6d} {turns / free:10.3f} {estimate / free:10.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
