#!/usr/bin/env python3
"""Time, peak memory and quality of the binary on large requests.

Runs `BINARY plan -` on each request with the default options and in paper
mode (options.refine false: the paper's RPEP + ISTC), one plan at a time,
and writes PREFIX.md (bench/results/<YYYY-MM-DD>-scale unless --out-prefix
says otherwise): command, binary, machine, and a row a run with wall and
CPU seconds, peak RSS, llp/LB and the stage timings, or `timeout` when the
binary answered 504 (exit 3), which is a figure, not a failure.

    bench/make_large.py build/large
    bench/scale.py build/gridsweep build/large/*.json
"""
import argparse
import os
import sys

import plan_process

MODES = {"default": {}, "paper": {"refine": False}}


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary", help="the gridsweep binary")
    parser.add_argument("requests", nargs="+", help="request files (JSON)")
    parser.add_argument("--modes", default="default,paper",
                        help="comma-separated, of %s (default: both)" % ", ".join(MODES))
    parser.add_argument("--timeout-ms", type=int,
                        help="options.timeout_ms of every run (default: the request's own or the binary's)")
    parser.add_argument("--out-prefix", help="write PREFIX.md")
    return parser.parse_args()


def outcome(run):
    if run.ok:
        return "planned"
    if run.timed_out:
        return "timeout (504)"
    return "exit %d: %s" % (run.exit_code, run.response.get("title", run.response.get("unparsed", "")))


def cell_count(request):
    return sum(row.count(".") for row in request["map"]["cells"])


def table_row(name, mode, request, run):
    m = run.metrics
    ratio = run.llp_ratio()
    ms = lambda key: "%.0f" % m[key] if key in m else ""
    return [name, mode, cell_count(request), len(request["robots"]), outcome(run), "%.2f" % run.wall_s,
            "%.2f" % run.cpu_s, "%.0f" % run.max_rss_mb, m.get("llp", ""), m.get("lower_bound", ""),
            "" if ratio is None else "%.3f" % ratio, ms("partition_ms"), ms("path_ms"), ms("refine_ms"),
            ms("total_ms"), m.get("refine_stopped_by", "")]


HEADER = ["map", "options", "free cells", "robots", "outcome", "wall s", "cpu s", "peak RSS MB", "llp", "LB",
          "llp/LB", "partition ms", "path ms", "refine ms", "total ms", "refine stopped by"]


def main():
    args = parse_args()
    modes = [m for m in args.modes.split(",") if m]
    unknown = [m for m in modes if m not in MODES]
    if unknown:
        sys.exit("unknown mode %s (known: %s)" % (", ".join(unknown), ", ".join(MODES)))
    prefix = args.out_prefix or plan_process.default_prefix("scale")
    os.makedirs(os.path.dirname(os.path.abspath(prefix)), exist_ok=True)
    origin = plan_process.provenance(args.binary)
    timeout = {"timeout_ms": args.timeout_ms} if args.timeout_ms else {}
    kill_after = 2 * (args.timeout_ms or 300000) / 1000.0 + 60
    rows = []
    for path in args.requests:
        request = plan_process.load_request(path)
        name = plan_process.request_name(path)
        for mode in modes:
            run = plan_process.run_plan(args.binary, plan_process.with_options(request, **MODES[mode], **timeout),
                                        kill_after_s=kill_after)
            rows.append(table_row(name, mode, request, run))
            print("%s %s: %s, %.1f s wall, %.0f MB, llp/LB %s" % (name, mode, outcome(run), run.wall_s,
                                                                  run.max_rss_mb, rows[-1][10] or "-"),
                  file=sys.stderr, flush=True)
    lines = ["# Scale", ""] + origin.markdown_lines() + [
        "", "`default`: the request's options; `paper`: `\"refine\": false`. CPU seconds and peak RSS are the "
        "child process's own (os.wait4). A timeout is the binary's 504 (exit 3).", ""]
    lines += plan_process.markdown_table(HEADER, rows)
    with open(prefix + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote %s.md" % prefix)
    return 0


if __name__ == "__main__":
    sys.exit(main())
