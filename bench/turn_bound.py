#!/usr/bin/env python3
"""A lower bound on the turns any plan of a request needs, to read turns/cell against.

A path splits into straight pieces at every change of direction, so it has at
least (pieces - 1) turns (a reversal counts 2 but starts one new piece). Each
piece lies in one maximal free run of a row or a column, and the pieces of all
robots cover every free cell, so there are at least as many pieces as the
fewest runs that cover the free cells. That minimum is a minimum vertex cover
of the bipartite graph whose nodes are the row runs and the column runs and
whose edges are the cells, which by Konig's theorem is its maximum matching.
Hence: total turns >= max matching - robots.

The bound ignores that parallel pieces have to be joined (a boustrophedon
spends two turns per row, one piece here), so real plans sit well above it;
it says how much of a turns/cell figure no planner can remove.

usage: bench/turn_bound.py REQUEST.json...   (requests with a map.cells grid)
"""

import json
import sys
from collections import deque


def runs(rows):
    """Each free cell's row run and column run, numbered, and the run counts."""
    height, width = len(rows), len(rows[0])
    row_run, col_run = {}, {}
    count_rows = count_cols = 0
    for r in range(height):
        for c in range(width):
            if rows[r][c] != ".":
                continue
            if c == 0 or rows[r][c - 1] != ".":
                count_rows += 1
            row_run[(r, c)] = count_rows - 1
    for c in range(width):
        for r in range(height):
            if rows[r][c] != ".":
                continue
            if r == 0 or rows[r - 1][c] != ".":
                count_cols += 1
            col_run[(r, c)] = count_cols - 1
    return row_run, col_run, count_rows, count_cols


def max_matching(adjacent, left, right):
    """Hopcroft-Karp, iterative (a 512x512 map has runs by the ten thousand)."""
    unmatched = -1
    mate_left, mate_right = [unmatched] * left, [unmatched] * right
    while True:
        # Layers from the free left nodes by alternating paths.
        layer = [-1] * left
        queue = deque(u for u in range(left) if mate_left[u] == unmatched)
        for u in queue:
            layer[u] = 0
        reachable_free = False
        while queue:
            u = queue.popleft()
            for v in adjacent[u]:
                w = mate_right[v]
                if w == unmatched:
                    reachable_free = True
                elif layer[w] < 0:
                    layer[w] = layer[u] + 1
                    queue.append(w)
        if not reachable_free:
            return sum(1 for m in mate_left if m != unmatched)
        # Augment along shortest paths, depth first, with an explicit stack.
        position = [0] * left
        for root in range(left):
            if mate_left[root] != unmatched or layer[root] != 0:
                continue
            stack = [root]
            while stack:
                u = stack[-1]
                if position[u] == len(adjacent[u]):
                    layer[u] = -1  # a dead end this phase
                    stack.pop()
                    continue
                v = adjacent[u][position[u]]
                position[u] += 1
                w = mate_right[v]
                if w == unmatched:
                    # Flip the path root .. u, v.
                    for depth in range(len(stack) - 1, -1, -1):
                        x = stack[depth]
                        y = adjacent[x][position[x] - 1]
                        mate_left[x], mate_right[y] = y, x
                    break
                if layer[w] == layer[u] + 1:
                    stack.append(w)


def bound(request):
    rows = request["map"]["cells"]
    robots = len(request["robots"])
    row_run, col_run, count_rows, count_cols = runs(rows)
    adjacent = [[] for _ in range(count_rows)]
    for cell, h in row_run.items():
        adjacent[h].append(col_run[cell])
    pieces = max_matching(adjacent, count_rows, count_cols)
    return len(row_run), robots, pieces, max(0, pieces - robots)


def main(paths):
    if not paths:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    print(f"{'request':28} {'free':>6} {'robots':>6} {'pieces':>6} {'turns>=':>7} {'per cell':>8}")
    for path in paths:
        with open(path, encoding="utf-8") as f:
            request = json.load(f)
        if "cells" not in request.get("map", {}):
            print(f"{path}: no map.cells grid, skipped", file=sys.stderr)
            continue
        free, robots, pieces, turns = bound(request)
        name = path.rsplit("/", 1)[-1].removesuffix(".json")
        print(f"{name:28} {free:6d} {robots:6d} {pieces:6d} {turns:7d} {turns / free:8.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
