#!/usr/bin/env python3
"""The trade-off of issue 20 as a picture: turns per cell against llp/LB,
one point a turn cost (0 to 4), one line a pattern and map group, for
pattern "lanes" and "spanning_tree". Groups: paper-a-1..5 (means) and each
open map. Writes an SVG (bench/svg_chart.py) and a CSV of the points.

    bench/lanes_tradeoff.py build/gridsweep [--shared DIR] [--svg FILE] [--csv FILE]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess

import svg_chart

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "shared", "bench")
GROUPS = {
    "paper-a (mean)": [f"maps/paper-a-{k}" for k in range(1, 6)],
    "aligned-40-4-1": ["maps/aligned-40-4-1"],
    "empty-32-32-k4": ["real/empty-32-32-k4"],
    "empty-64-64-k16": ["real/empty-64-64-k16"],
}
TURN_COSTS = [0, 1, 2, 3, 4]
PATTERNS = ["spanning_tree", "lanes"]


def figures(binary, path, pattern, turn_cost):
    body = json.load(open(path))
    body.setdefault("options", {}).update(pattern=pattern, turn_cost=turn_cost)
    done = subprocess.run([binary, "plan", "-"], input=json.dumps(body), capture_output=True, text=True,
                          check=True)
    m = json.loads(done.stdout)["metrics"]
    return m["tpt"] / m["free_cells"], m["llp_ratio"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("--shared", default=SHARED)
    parser.add_argument("--svg", default=os.path.join(HERE, "results", "2026-12-22-lanes-tradeoff.svg"))
    parser.add_argument("--csv", default=os.path.join(HERE, "results", "2026-12-22-lanes-tradeoff.csv"))
    args = parser.parse_args()
    rows, series = [], []
    for g, (group, maps) in enumerate(GROUPS.items()):
        for p, pattern in enumerate(PATTERNS):
            points = []
            for turn_cost in TURN_COSTS:
                got = [figures(args.binary, os.path.join(args.shared, m + ".json"), pattern, turn_cost) for m in maps]
                point = (statistics.mean(t for t, _ in got), statistics.mean(r for _, r in got))
                points.append(point)
                rows.append([group, pattern, turn_cost, f"{point[0]:.4f}", f"{point[1]:.4f}"])
                print(group, pattern, turn_cost, f"{point[0]:.3f} {point[1]:.3f}", flush=True)
            series.append(svg_chart.Series(label=f"{group}, {pattern}", points=points,
                                           colour=svg_chart.PALETTE[g], dash=svg_chart.DASHES[p],
                                           point_labels=[f"tc {t}" for t in TURN_COSTS]))
    chart = svg_chart.Chart(title="Turns per cell against llp/LB, turn cost 0 to 4",
                            x_label="turns per free cell (log)", y_label="llp / LB",
                            caption="bench/lanes_tradeoff.py; solid: spanning_tree, dashed: lanes; "
                                    "one point a turn cost", series=series, y_from=1.0)
    with open(args.svg, "w") as f:
        f.write(svg_chart.render(chart))
    with open(args.csv, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["group", "pattern", "turn_cost", "turns_per_cell", "llp_over_lb"])
        writer.writerows(rows)


if __name__ == "__main__":
    main()
