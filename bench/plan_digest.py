#!/usr/bin/env python3
"""Digests of the plans gridsweep gives for a set of requests, timings aside.

A change meant to leave plans alone (a clean-up, a speed-up) is checked by
recording digests before it and comparing after:

    bench/plan_digest.py record build/gridsweep before.txt
    bench/plan_digest.py check  build/gridsweep before.txt

The requests are every file of ../shared/bench/maps and ../shared/bench/real
(or the folders given with --requests), each with its own seed and with
seed 2, and with refine off (the paper's plan). A digest is the SHA-256 of the
response with every "*_ms" field removed, keys sorted.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DIRS = [os.path.join(HERE, "..", "..", "shared", "bench", d) for d in ("maps", "real")]


def strip_timings(value):
    if isinstance(value, dict):
        return {k: strip_timings(v) for k, v in value.items() if not k.endswith("_ms")}
    if isinstance(value, list):
        return [strip_timings(v) for v in value]
    return value


def variants(path):
    with open(path) as f:
        request = json.load(f)
    name = os.path.splitext(os.path.basename(path))[0]
    yield name, request
    second = json.loads(json.dumps(request))
    second.setdefault("options", {})["seed"] = 2
    yield name + "@seed2", second
    paper = json.loads(json.dumps(request))
    paper.setdefault("options", {})["refine"] = False
    yield name + "@paper", paper


def digest(binary, name, request):
    done = subprocess.run([binary, "plan", "-"], input=json.dumps(request).encode(),
                          capture_output=True, check=False)
    if done.returncode != 0:
        return name, "exit-%d:%s" % (done.returncode, hashlib.sha256(done.stderr).hexdigest()[:16])
    answer = strip_timings(json.loads(done.stdout))
    text = json.dumps(answer, sort_keys=True, separators=(",", ":"))
    return name, hashlib.sha256(text.encode()).hexdigest()


def all_digests(binary, dirs, jobs):
    work = []
    for d in dirs:
        for entry in sorted(os.listdir(d)):
            if entry.endswith(".json"):
                work.extend(variants(os.path.join(d, entry)))
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        return dict(pool.map(lambda w: digest(binary, *w), work))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["record", "check"])
    parser.add_argument("binary")
    parser.add_argument("file")
    parser.add_argument("--requests", nargs="*", default=DEFAULT_DIRS)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    digests = all_digests(args.binary, args.requests, args.jobs)
    if args.mode == "record":
        with open(args.file, "w") as f:
            for name in sorted(digests):
                f.write("%s %s\n" % (name, digests[name]))
        print("recorded %d plans in %s" % (len(digests), args.file))
        return 0
    with open(args.file) as f:
        recorded = dict(line.split() for line in f if line.strip())
    changed = sorted(n for n in recorded if digests.get(n) != recorded[n])
    missing = sorted(set(digests) - set(recorded))
    for n in changed:
        print("changed: %s" % n)
    for n in missing:
        print("not recorded: %s" % n)
    print("%d plans, %d identical, %d changed" % (len(recorded), len(recorded) - len(changed), len(changed)))
    return 1 if changed else 0


if __name__ == "__main__":
    sys.exit(main())
