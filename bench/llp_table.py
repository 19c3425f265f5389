#!/usr/bin/env python3
"""llp/LB and planning time of one or more gridsweep binaries over requests,
default options, as a markdown table: the figures a change to the planner's
quality is judged by.

    bench/llp_table.py --out bench/results/DATE-big-maps.md \\
        --binary before=/tmp/gridsweep.base --binary after=build/gridsweep \\
        ../shared/bench/real/*.json ../shared/bench/maps/paper-*-1.json

Runs are sequential, one plan at a time. Each row gives, per binary, llp/LB
and the plan's own total_ms; the last rows give the mean and the largest
llp/LB over the requests whose name does not start with "maze" (1-wide
mazes are reported, not targeted). Options given with --options (a JSON
object) are merged into every request's options.
"""
import argparse
import json
import os
import subprocess
import sys
import time


def run(binary, path, extra):
    with open(path) as f:
        request = json.load(f)
    request.setdefault("options", {}).update(extra)
    done = subprocess.run([binary, "plan", "-"], input=json.dumps(request).encode(), capture_output=True)
    if done.returncode != 0:
        return None
    metrics = json.loads(done.stdout)["metrics"]
    return {"ratio": metrics["llp"] / metrics["lower_bound"], "ms": metrics["total_ms"],
            "stopped": metrics.get("refine_stopped_by", "-"), "first": metrics.get("first_partition", "-")}


def git_head():
    done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return done.stdout.strip() or "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("requests", nargs="+")
    parser.add_argument("--binary", action="append", required=True, help="NAME=PATH, in column order")
    parser.add_argument("--options", default="{}")
    parser.add_argument("--out")
    args = parser.parse_args()
    binaries = [b.split("=", 1) for b in args.binary]
    extra = json.loads(args.options)
    lines = ["# llp/LB, default options" + (" + " + args.options if extra else ""), "",
             "Command: `bench/llp_table.py " + " ".join(sys.argv[1:]) + "`  ",
             "Commit: %s; %s; load average at start %.2f on %d cores." % (
                 git_head(), time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), os.getloadavg()[0],
                 os.cpu_count()), "",
             "| request | " + " | ".join("%s llp/LB | %s ms" % (n, n) for n, _ in binaries) + " |",
             "|---|" + "---|---|" * len(binaries)]
    targeted = {n: [] for n, _ in binaries}
    for path in args.requests:
        name = os.path.splitext(os.path.basename(path))[0]
        cells = []
        for label, binary in binaries:
            figures = run(binary, path, extra)
            if figures is None:
                cells += ["failed", "-"]
                continue
            cells += ["%.3f" % figures["ratio"], "%.0f" % figures["ms"]]
            if not name.startswith("maze"):
                targeted[label].append(figures["ratio"])
        lines.append("| %s | %s |" % (name, " | ".join(cells)))
        print(lines[-1], flush=True)
    for what, pick in (("mean", lambda v: sum(v) / len(v)), ("largest", max)):
        row = []
        for label, _ in binaries:
            values = targeted[label]
            row += ["%.3f" % pick(values) if values else "-", ""]
        lines.append("| **%s** (mazes aside) | %s |" % (what, " | ".join(row)))
    lines += ["", "ms is the plan's own total_ms (wall clock inside the process): compare ratios",
              "within one run; the machine is shared."]
    text = "\n".join(lines) + "\n"
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    print(text)


if __name__ == "__main__":
    main()
