#!/usr/bin/env python3
"""Plans in lanes against plans from spanning trees (issue 20); prints
figures, asserts nothing.

For every request given (by default the bench maps and real maps of
../shared/bench, and each paper-a map with its first robot alone) it plans
with options.pattern "lanes" and "spanning_tree" at turn_cost 3 and prints
turns per free cell, llp/LB, makespan_cost and metrics.total_ms of each;
then "auto" at turn_cost 3 (its makespan_cost, which pattern won, the
change against spanning_tree), and "auto" against "spanning_tree" at
turn_cost 0 (llp, which won, the time auto adds). Then the issue's targets,
each marked met or not. Everything else is left at its default.

    bench/lanes_bench.py build/gridsweep [REQUEST.json ...] [--shared DIR] [--out FILE.md]
"""
import argparse
import datetime
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "shared", "bench")
DEFAULT_MAPS = ["maps/aligned-40-4-1", "maps/aligned-40-8-2"] + [f"maps/paper-a-{k}" for k in range(1, 6)] + \
    [f"maps/paper-b-{k}" for k in range(1, 6)] + \
    ["real/" + n for n in ("empty-32-32-k4", "empty-64-64-k16", "random-32-32-10-k8", "random-32-32-20-k4",
                           "random-64-64-20-k8", "maze-32-32-2-k4", "lak103d-k16", "warehouse-10-20-10-2-1-k16",
                           "den520d-k32", "brc202d-k100", "ost000a-k24")] + ["maps/blocks-512-64"]
OPEN_MAPS = ("aligned-40-4-1", "empty-32-32-k4", "empty-64-64-k16")


def plan(binary, request, pattern, turn_cost):
    body = json.loads(json.dumps(request))
    body.setdefault("options", {}).update(pattern=pattern, turn_cost=turn_cost, timeout_ms=300000)
    done = subprocess.run([binary, "plan", "-"], input=json.dumps(body), capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{pattern} {turn_cost}: exit {done.returncode}: {done.stderr[:300]}")
    response = json.loads(done.stdout)
    m = response["metrics"]
    return {
        "tpc": m["tpt"] / m["free_cells"],
        "ratio": m["llp_ratio"],
        "llp": m["llp"],
        "cost": m.get("makespan_cost", m["llp"]),
        "ms": m["total_ms"],
        "won": response["algorithm"]["path_planner"],
    }


def requests(paths):
    """(name, request) pairs; the paper-a maps also with their first robot alone."""
    out = []
    for path in paths:
        request = json.load(open(path))
        name = os.path.splitext(os.path.basename(path))[0]
        out.append((name, request))
        if name.startswith("paper-a-"):
            alone = dict(request, robots=request["robots"][:1])
            out.append((name + " (1 robot)", alone))
    return out


def verdict(ok):
    return "met" if ok else "**not met**"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("requests", nargs="*")
    parser.add_argument("--out")
    parser.add_argument("--shared", default=SHARED, help="the shared bench folder (maps/, real/)")
    args = parser.parse_args()
    paths = args.requests or [os.path.join(args.shared, m + ".json") for m in DEFAULT_MAPS]
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                            cwd=HERE).stdout.strip()
    lines = [f"# Lanes against spanning trees, {datetime.date.today()}", "",
             f"Command: `bench/lanes_bench.py {' '.join(sys.argv[1:])}`  ",
             f"Commit: {commit}; load average at start {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; "
             "ms are metrics.total_ms on a shared machine (noisy).", "",
             "Turn cost 3 for lanes, spanning_tree (st) and auto; turn cost 0 for the last columns "
             "(auto against spanning_tree: llp, and the ms auto adds).", "",
             "| map | lanes turns/cell | lanes llp/LB | lanes ms | st turns/cell | st llp/LB | st cost | st ms "
             "| auto cost | auto won | auto vs st | tc0 st llp | tc0 auto llp | tc0 auto won | tc0 auto +ms |",
             "|" + "---|" * 15]
    rows = {}
    for name, request in requests(paths):
        lanes = plan(args.binary, request, "lanes", 3)
        tree = plan(args.binary, request, "spanning_tree", 3)
        auto = plan(args.binary, request, "auto", 3)
        tree0 = plan(args.binary, request, "spanning_tree", 0)
        auto0 = plan(args.binary, request, "auto", 0)
        rows[name] = (lanes, tree, auto, tree0, auto0)
        change = (auto["cost"] - tree["cost"]) / tree["cost"] * 100
        line = (f"| {name} | {lanes['tpc']:.3f} | {lanes['ratio']:.3f} | {lanes['ms']:.0f} | {tree['tpc']:.3f} | "
                f"{tree['ratio']:.3f} | {tree['cost']:.0f} | {tree['ms']:.0f} | {auto['cost']:.0f} | {auto['won']} | "
                f"{change:+.1f} % | {tree0['llp']} | {auto0['llp']} | {auto0['won']} | "
                f"{auto0['ms'] - tree0['ms']:+.0f} |")
        lines.append(line)
        print(line, flush=True)

    def lanes_target(names, tpc, ratio):
        got = [rows[n][0] for n in names if n in rows]
        ok = all(g["tpc"] <= tpc and (ratio is None or g["ratio"] <= ratio) for g in got)
        figures = ", ".join(f"{n} {rows[n][0]['tpc']:.3f}/{rows[n][0]['ratio']:.3f}" for n in names if n in rows)
        return ok, figures

    paper_a = [n for n in rows if n.startswith("paper-a-") and "robot" not in n]
    paper_a_one = [n for n in rows if n.startswith("paper-a-") and "robot" in n]
    lines += ["", "## Targets (issue 20)", ""]
    ok, figures = lanes_target([n for n in OPEN_MAPS], 0.08, 1.05)
    lines.append(f"- lanes on open maps <= 0.08 turns/cell at llp/LB <= 1.05: {verdict(ok)} ({figures})")
    ok, figures = lanes_target(paper_a, 0.13, 1.10)
    lines.append(f"- lanes on paper-a, 4 robots, <= 0.13 at llp/LB <= 1.10: {verdict(ok)} ({figures})")
    ok, figures = lanes_target(paper_a_one, 0.10, None)
    lines.append(f"- lanes on paper-a, 1 robot, <= 0.10 turns/cell: {verdict(ok)} ({figures})")
    for group, names in (("paper-a (mean)", paper_a), ("open maps (each)", [n for n in OPEN_MAPS if n in rows])):
        if not names:
            continue
        changes = [(rows[n][2]["cost"] - rows[n][1]["cost"]) / rows[n][1]["cost"] for n in names]
        if group.startswith("paper-a"):
            mean_tree = statistics.mean(rows[n][1]["cost"] for n in names)
            mean_auto = statistics.mean(rows[n][2]["cost"] for n in names)
            cut = (mean_tree - mean_auto) / mean_tree
            lines.append(f"- auto at turn_cost 3, {group}, >= 12 % below spanning_tree: {verdict(cut >= 0.12)} "
                         f"(mean {mean_tree:.0f} -> {mean_auto:.0f}, {-cut * 100:+.1f} %)")
        else:
            lines.append(f"- auto at turn_cost 3, {group}, >= 12 % below spanning_tree: "
                         f"{verdict(all(c <= -0.12 for c in changes))} (" +
                         ", ".join(f"{n} {c * 100:+.1f} %" for n, c in zip(names, changes)) + ")")
    worse = [n for n in rows if rows[n][2]["cost"] > rows[n][1]["cost"] + 1e-9 or rows[n][4]["llp"] > rows[n][3]["llp"]]
    lines.append(f"- auto never worse than spanning_tree (turn_cost 3 and 0): {verdict(not worse)}"
                 + (f" (worse: {', '.join(worse)})" if worse else ""))
    small = [rows[n][0]["ms"] for n in ("aligned-40-4-1",) if n in rows]
    if small:
        lines.append(f"- lanes <= 50 ms on 40x40 with 4 robots: {verdict(small[0] <= 50)} (aligned-40-4-1 {small[0]:.0f} ms)")
    if "blocks-512-64" in rows:
        ms = rows["blocks-512-64"][0]["ms"]
        lines.append(f"- lanes <= 5 s on blocks-512-64: {verdict(ms <= 5000)} ({ms:.0f} ms)")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
