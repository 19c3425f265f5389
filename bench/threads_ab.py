#!/usr/bin/env python3
"""Wall and CPU time of the same requests planned on 1 and on N threads.

For each request, `--runs` runs of each thread count, the counts
alternating (1, N, 1, N, ...) so that a change in the machine's load
falls on both; the medians are written as a markdown table, with whether
every run of a request gave the same plan (the SHA-256 of its response,
timings aside, as bench/plan_digest.py takes it).

    bench/threads_ab.py build/gridsweep ../shared/bench/real/den520d-k32.json --threads 2
"""
import argparse
import hashlib
import json
import statistics
import sys

import plan_digest
import plan_process


def plan_hash(run):
    text = json.dumps(plan_digest.strip_timings(run.response), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def measure(binary, path, counts, runs):
    """Per thread count, its runs' (wall, cpu) and the set of plan hashes of all runs."""
    request = plan_process.load_request(path)
    times = {t: [] for t in counts}
    hashes = set()
    for _ in range(runs):
        for t in counts:
            run = plan_process.run_plan(binary, plan_process.with_options(request, threads=t))
            if not run.ok:
                sys.exit("%s with %d threads: exit %d" % (path, t, run.exit_code))
            times[t].append((run.wall_s, run.cpu_s))
            hashes.add(plan_hash(run))
            print("%s threads %d: %.2f s wall, %.2f s cpu" % (plan_process.request_name(path), t, run.wall_s,
                                                             run.cpu_s), file=sys.stderr)
    return times, hashes


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("binary")
    parser.add_argument("requests", nargs="+")
    parser.add_argument("--threads", type=int, default=2, help="the count compared with 1 (default 2)")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--out", default=plan_process.default_prefix("threads") + ".md")
    args = parser.parse_args()
    prov = plan_process.provenance(args.binary)
    counts = [1, args.threads]
    rows = []
    for path in args.requests:
        times, hashes = measure(args.binary, path, counts, args.runs)
        wall = {t: statistics.median(w for w, _ in times[t]) for t in counts}
        cpu = {t: statistics.median(c for _, c in times[t]) for t in counts}
        rows.append([plan_process.request_name(path), "%.2f" % wall[1], "%.2f" % wall[args.threads],
                     "%.2fx" % (wall[1] / wall[args.threads]), "%.2f" % cpu[1], "%.2f" % cpu[args.threads],
                     "yes" if len(hashes) == 1 else "no (%d plans)" % len(hashes)])
    n = args.threads
    header = ["request", "wall 1 (s)", "wall %d (s)" % n, "speed-up", "cpu 1 (s)", "cpu %d (s)" % n,
              "same plan"]
    lines = ["# Refinement on 1 and %d threads" % n, ""] + prov.markdown_lines() + [
        "", "Medians of %d runs per thread count, the counts alternating; default options otherwise." % args.runs,
        ""] + plan_process.markdown_table(header, rows)
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote %s" % args.out)


if __name__ == "__main__":
    main()
