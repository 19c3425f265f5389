#!/usr/bin/env python3
"""The anytime curve: llp/LB against time for a ladder of refinement budgets.

For each request it runs `BINARY plan -` once per budget of the ladder
(options.refine_iterations) and once with the automatic budget
(refine_iterations 0, the default), for each thread count given with
--threads (options.threads; skipped when the binary refuses the field),
one plan at a time. It writes PREFIX.csv (one row a run), PREFIX.svg (one
line a map through its budgets, the default run as a diamond) and PREFIX.md
(command, binary, machine, table), PREFIX being
bench/results/<YYYY-MM-DD>-anytime unless --out-prefix says otherwise.

    bench/anytime_curve.py build/gridsweep ../shared/bench/real/den520d-k32.json \\
        --budgets 250,1000,4000,16000 --threads 1,2
"""
import argparse
import csv
import os
import sys

import plan_process
import svg_chart

DEFAULT_BUDGETS = "250,500,1000,2000,4000,8000,16000,32000"
AUTO = 0  # options.refine_iterations 0: the planner picks the budget
COLUMNS = ["map", "threads", "budget", "exit", "llp", "lower_bound", "llp_lb", "wall_s", "cpu_s",
           "refine_ms", "total_ms", "refine_iterations_run", "refine_stopped_by"]


def int_list(text):
    return [int(v) for v in text.split(",") if v.strip()]


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary", help="the gridsweep binary")
    parser.add_argument("requests", nargs="+", help="request files (JSON)")
    parser.add_argument("--budgets", type=int_list, default=int_list(DEFAULT_BUDGETS),
                        help="refine_iterations ladder, comma-separated (default %s)" % DEFAULT_BUDGETS)
    parser.add_argument("--threads", type=int_list, default=[],
                        help="options.threads values, comma-separated (default: the field is not sent)")
    parser.add_argument("--timeout-ms", type=int, default=300000, help="options.timeout_ms of every run")
    parser.add_argument("--x", choices=["auto", "cpu", "wall"], default="auto",
                        help="time axis: process CPU seconds or wall seconds; auto is wall when "
                             "several thread counts ran (CPU time hides a speed-up), else CPU "
                             "(steadier on a shared machine)")
    parser.add_argument("--out-prefix", help="write PREFIX.csv, PREFIX.svg, PREFIX.md")
    return parser.parse_args()


def run_row(binary, request, name, budget, threads, timeout_ms):
    options = {"refine_iterations": budget, "timeout_ms": timeout_ms}
    if threads is not None:
        options["threads"] = threads
    run = plan_process.run_plan(binary, plan_process.with_options(request, **options),
                                kill_after_s=2 * timeout_ms / 1000.0 + 60)
    m = run.metrics
    ratio = run.llp_ratio()
    row = {"map": name, "threads": "" if threads is None else threads, "budget": budget,
           "exit": run.exit_code, "llp": m.get("llp", ""), "lower_bound": m.get("lower_bound", ""),
           "llp_lb": "" if ratio is None else "%.4f" % ratio, "wall_s": "%.3f" % run.wall_s,
           "cpu_s": "%.3f" % run.cpu_s, "refine_ms": m.get("refine_ms", ""), "total_ms": m.get("total_ms", ""),
           "refine_iterations_run": m.get("refine_iterations_run", ""),
           "refine_stopped_by": m.get("refine_stopped_by", "")}
    return row


def describe(row):
    budget = "auto" if row["budget"] == AUTO else row["budget"]
    threads = " threads %s" % row["threads"] if row["threads"] != "" else ""
    result = "llp/LB %s" % row["llp_lb"] if row["exit"] == 0 else "exit %s" % row["exit"]
    return "%s budget %s%s: %s, %s s wall, %s s cpu" % (row["map"], budget, threads, result,
                                                      row["wall_s"], row["cpu_s"])


PROBE = {"map": {"rows": 1, "cols": 2, "cells": [".."]}, "robots": [{"id": "r1", "start": [0, 0]}]}


def usable_thread_counts(args):
    """The thread counts to run ([None]: the field is not sent) and a note when the binary refuses it."""
    if not args.threads:
        return [None], ""
    probe = plan_process.run_plan(args.binary, plan_process.with_options(PROBE, threads=args.threads[0]))
    if not probe.refused_field("/options/threads"):
        return args.threads, ""
    return [None], ("The binary refused `options.threads` (422, not a field of options): thread counts "
                    "%s were skipped; every run uses the binary's default." % ",".join(map(str, args.threads)))


def all_runs(args, thread_counts):
    rows = []
    for path in args.requests:
        request = plan_process.load_request(path)
        name = plan_process.request_name(path)
        for threads in thread_counts:
            for budget in [AUTO] + args.budgets:
                row = run_row(args.binary, request, name, budget, threads, args.timeout_ms)
                print(describe(row), file=sys.stderr, flush=True)
                rows.append(row)
    return rows


def time_axis(choice, thread_counts):
    if choice != "auto":
        return choice
    return "wall" if len(thread_counts) > 1 else "cpu"


def short_count(n):
    """2000 -> 2k, 250 -> 250: budget labels that fit beside a point."""
    return "%gk" % (n / 1000) if n >= 1000 and n % 100 == 0 else str(n)


def chart_point(row, axis):
    """(seconds, llp/LB) of a run; a log axis cannot show 0 s."""
    return max(float(row[axis + "_s"]), 1e-3), float(row["llp_lb"])


def series_of(rows, axis):
    """One svg_chart.Series a (map, threads): the ladder as a line, the default as a marker."""
    runs_of = {}
    for row in rows:
        if row["exit"] == 0:
            runs_of.setdefault((row["map"], row["threads"]), []).append(row)
    maps = list(dict.fromkeys(m for m, _ in runs_of))
    threads = list(dict.fromkeys(t for _, t in runs_of))
    series = []
    for (name, t), runs in runs_of.items():
        ladder = sorted((r for r in runs if r["budget"] != AUTO), key=lambda r: r["budget"])
        label = name if len(threads) < 2 else "%s, %s thread%s" % (name, t, "" if t == 1 else "s")
        series.append(svg_chart.Series(
            label=label, points=[chart_point(r, axis) for r in ladder],
            colour=svg_chart.PALETTE[maps.index(name) % len(svg_chart.PALETTE)],
            dash=svg_chart.DASHES[threads.index(t) % len(svg_chart.DASHES)],
            marked=[chart_point(r, axis) for r in runs if r["budget"] == AUTO],
            point_labels=[short_count(r["budget"]) for r in ladder]))
    return series


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)


def write_svg(path, rows, axis, origin, budgets):
    series = series_of(rows, axis)
    if not series:
        return False
    chart = svg_chart.Chart(
        title="Anytime curve: llp/LB against %s, refine_iterations %s..%s" % (
            "process CPU time" if axis == "cpu" else "wall-clock time", min(budgets), max(budgets)),
        x_label=("CPU" if axis == "cpu" else "wall") + " seconds of the whole plan (log scale)",
        y_label="llp / lower bound (1 is the bound)", caption=origin.label(), series=series,
        marker_label="default (auto budget)", y_from=1.0,
        legend_notes=["dots: refine_iterations", "fixed at the label"])
    with open(path, "w") as f:
        f.write(svg_chart.render(chart))
    return True


def write_markdown(path, rows, origin, note, svg_name):
    lines = ["# Anytime curve", ""] + origin.markdown_lines() + [""]
    if note:
        lines += [note, ""]
    if svg_name:
        lines += ["![llp/LB against time](%s)" % svg_name, ""]
    lines += ["Budget `auto` is `refine_iterations` 0 (the default); empty cells are metrics the "
              "binary does not report.", ""]
    header = ["map", "threads", "budget", "iterations run", "stopped by", "llp", "LB", "llp/LB",
              "wall s", "cpu s", "refine ms", "total ms"]
    table = [[r["map"], r["threads"], "auto" if r["budget"] == AUTO else r["budget"],
              r["refine_iterations_run"], r["refine_stopped_by"], r["llp"], r["lower_bound"],
              r["llp_lb"] if r["exit"] == 0 else "exit %s" % r["exit"], r["wall_s"], r["cpu_s"],
              r["refine_ms"], r["total_ms"]] for r in rows]
    lines += plan_process.markdown_table(header, table)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    args = parse_args()
    prefix = args.out_prefix or plan_process.default_prefix("anytime")
    os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    origin = plan_process.provenance(args.binary)
    thread_counts, note = usable_thread_counts(args)
    if note:
        print(note, file=sys.stderr)
    rows = all_runs(args, thread_counts)
    write_csv(prefix + ".csv", rows)
    drew = write_svg(prefix + ".svg", rows, time_axis(args.x, thread_counts), origin, args.budgets)
    write_markdown(prefix + ".md", rows, origin, note, os.path.basename(prefix) + ".svg" if drew else "")
    print("wrote %s.csv, %s.md%s" % (prefix, prefix, ", %s.svg" % prefix if drew else " (no plan to draw)"))
    return 0 if all(r["exit"] == 0 for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
