#!/usr/bin/env python3
"""How good and how stable repairs are (issue 19, section 4); prints
figures, asserts nothing.

For every request of the folders given (../shared/bench/maps by default):
plan it, then repair the plan with robot 0 failing at a third and at two
thirds of its path while every other robot is at the same share of its own.
For each repair it prints the remaining llp, the remaining lower bound, the
llp of a fresh default plan of the same remainder (same current cells,
cells to cover and zones: the remainder request with default options), the
share of the surviving robots' cells still to cover that changed robot, and
the repair's planning time (metrics.total_ms, one thread).

    bench/repair_bench.py build/gridsweep [--requests DIR ...] [--out FILE.md]
"""
import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DIRS = [os.path.join(HERE, "..", "..", "shared", "bench", "maps")]


def run(binary, args, stdin=None):
    done = subprocess.run([binary] + args, input=stdin, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: exit {done.returncode}: {done.stderr[:300]}")
    return json.loads(done.stdout)


def surviving_cells(response, progress, failed, remainder):
    """Cells still to cover (free, not swept, not no-go in the remainder)
    whose robot in the original plan carries on."""
    swept = set()
    for robot, p in zip(response["robots"], progress):
        swept.update(tuple(c) for c in robot["path"][:p])
    blocked = set()
    for zone in remainder["map"].get("zones", []):
        if zone["kind"] == "no_go" and "cells" in zone:
            (r0, c0), (r1, c1) = zone["cells"]
            blocked.update((r, c) for r in range(min(r0, r1), max(r0, r1) + 1) for c in range(min(c0, c1), max(c0, c1) + 1))
    count = 0
    for r, row in enumerate(response["assignment"]):
        for c, owner in enumerate(row):
            if owner >= 0 and owner != failed and (r, c) not in swept and (r, c) not in blocked:
                count += 1
    return count


def repair_case(binary, request_path, response, share, tmp):
    robots = response["robots"]
    progress = [max(1, round(len(r["path"]) * share)) for r in robots]
    body = {"robots": [{"id": r["id"], "progress": p} for r, p in zip(robots, progress)]}
    body["robots"][0]["status"] = "failed"
    files = {name: os.path.join(tmp, name) for name in ("response.json", "progress.json", "remainder.json")}
    with open(files["response.json"], "w") as f:
        json.dump(response, f)
    with open(files["progress.json"], "w") as f:
        json.dump(body, f)
    repaired = run(binary, ["repair", request_path, files["response.json"], files["progress.json"],
                            "--request-out", files["remainder.json"]])
    with open(files["remainder.json"]) as f:
        remainder = json.load(f)
    fresh_request = dict(remainder)
    fresh_request["options"] = {k: v for k, v in remainder.get("options", {}).items() if k == "timeout_ms"}
    fresh = run(binary, ["plan", "-"], json.dumps(fresh_request))
    m = repaired["metrics"]
    left = surviving_cells(response, progress, 0, remainder)
    return {"llp": m["llp"], "lb": m["lower_bound"], "fresh_llp": fresh["metrics"]["llp"],
            "reassigned": m["reassigned_cells"], "surviving_left": left, "ms": m["total_ms"],
            "cells": m["free_cells"], "robots": m["robots"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("binary")
    parser.add_argument("--requests", nargs="+", default=DEFAULT_DIRS)
    parser.add_argument("--out", help="also write the table to this markdown file")
    args = parser.parse_args()
    lines = ["| map | robot 0 fails at | cells left | robots | llp | LB | llp/LB | fresh llp | llp/fresh | reassigned | ms |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    ratios_fresh, ratios_lb, shares = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for folder in args.requests:
            for name in sorted(os.listdir(folder)):
                if not name.endswith(".json"):
                    continue
                path = os.path.join(folder, name)
                response = run(args.binary, ["plan", path])
                if len(response["robots"]) < 2:
                    continue
                for share, label in ((1 / 3, "1/3"), (2 / 3, "2/3")):
                    case = repair_case(args.binary, path, response, share, tmp)
                    ratio_fresh = case["llp"] / case["fresh_llp"]
                    ratio_lb = case["llp"] / case["lb"]
                    share_moved = case["reassigned"] / case["surviving_left"] if case["surviving_left"] else 0.0
                    ratios_fresh.append(ratio_fresh)
                    ratios_lb.append(ratio_lb)
                    shares.append(share_moved)
                    lines.append(f"| {name[:-5]} | {label} | {case['cells']} | {case['robots']} | {case['llp']} | {case['lb']} | "
                                 f"{ratio_lb:.3f} | {case['fresh_llp']} | {ratio_fresh:.3f} | "
                                 f"{case['reassigned']} ({100 * share_moved:.1f} %) | {case['ms']:.0f} |")
                    print(lines[-1], flush=True)
    summary = (f"\nmean llp / fresh llp {statistics.mean(ratios_fresh):.3f}, mean llp / LB "
               f"{statistics.mean(ratios_lb):.3f}, mean reassigned share {100 * statistics.mean(shares):.1f} % "
               f"(max {100 * max(shares):.1f} %), over {len(shares)} repairs")
    print(summary)
    if args.out:
        with open(args.out, "w") as f:
            f.write(f"# Repairs of the bench maps, {datetime.date.today().isoformat()}\n\n")
            f.write("`bench/repair_bench.py build/gridsweep --out THIS_FILE`: robot 0 fails at a third and at two\n"
                    "thirds of its path, the others at the same share of theirs; a fresh plan is the\n"
                    "remainder request with default options. Reassigned: cells still to cover whose robot\n"
                    "carries on and that changed robot, as a share of those cells. ms: the repair's\n"
                    "metrics.total_ms on a shared 2-core machine (noisy).\n\n")
            f.write("\n".join(lines) + "\n" + summary + "\n")


if __name__ == "__main__":
    sys.exit(main())
