#!/usr/bin/env python3
"""Bounded soak test of `gridsweep serve` (issue 8).

Starts the server on a fresh data directory, drives it with wrk and
soak.lua (sync and async plans of a small map, GETs and DELETEs of the async
ones, /healthz, plan lists, and deliberate 400/404/405/415 requests), samples
the server's resident memory and open file descriptors to a CSV, then checks:

  1. every answer is the one its request should get (a plan may also get the
     deliberate 503 of a full queue); no socket errors, no failed async plan;
  2. RSS and fd count are flat: the median of the last window is within the
     tolerance of the median of the first window after warm-up;
  3. /metrics gridsweep_http_requests_total equals what the client sent, per
     method, route and status (this script's own /readyz probes and /metrics
     scrapes included).

Exits 1 when a check fails.

    bench/load/soak.py --build build-soak                  # 10 minutes
    bench/load/soak.py --build build-soak --seconds 60     # a short run

Runs shorter than 2 minutes check answers and /metrics only: their windows
would still sit in the warm-up, where memory grows by design.
"""
import argparse
import http.client
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
SHORTEST_FLATNESS_RUN_S = 120
METRIC_LINE = re.compile(
    r'^gridsweep_http_requests_total\{method="([^"]*)",route="([^"]*)",status="(\d+)"\} (\d+)$', re.M)


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default="build", help="build dir holding the gridsweep binary")
    parser.add_argument("--seconds", type=int, default=600, help="length of the load (default 600)")
    parser.add_argument("--connections", type=int, default=4, help="wrk connections, one per thread (default 4)")
    parser.add_argument("--delay-ms", type=int, default=20, help="pause of each connection between requests")
    parser.add_argument("--sample-s", type=float, default=5, help="seconds between RSS/fd samples")
    parser.add_argument("--map", default=os.path.join(REPO, "bench/smoke/rooms-12-3.json"),
                        help="plan request the plans post (default: the 12x12 smoke map)")
    parser.add_argument("--workers", type=int, default=0, help="server planning workers (0: one per core)")
    parser.add_argument("--port", type=int, default=int(os.environ.get("GRIDSWEEP_SOAK_PORT", "18100")))
    parser.add_argument("--csv", help="where the samples go (default BUILD/soak.csv)")
    parser.add_argument("--rss-tolerance-pct", type=float, default=10.0)
    parser.add_argument("--rss-tolerance-mb", type=float, default=4.0)
    parser.add_argument("--fd-tolerance", type=int, default=None,
                        help="extra fds allowed at the end (default: connections + 2)")
    return parser.parse_args()


class Client:
    """This script's own requests, counted like wrk's, for the /metrics check."""

    def __init__(self, port):
        self.port = port
        self.counts = {}

    def get(self, path, timeout=10):
        conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        try:
            conn.request("GET", path)
            answer = conn.getresponse()
            body = answer.read()
        finally:
            conn.close()
        key = ("GET", path, answer.status)
        self.counts[key] = self.counts.get(key, 0) + 1
        return answer.status, body.decode()


def wait_ready(client, server):
    for _ in range(200):
        if server.poll() is not None:
            raise SystemExit(f"server exited with {server.returncode} before it was ready")
        try:
            if client.get("/readyz", timeout=2)[0] == 200:
                return
        except OSError:
            pass
        time.sleep(0.05)
    raise SystemExit("server did not become ready")


def sample(pid):
    with open(f"/proc/{pid}/status") as status:
        fields = dict(line.split(":", 1) for line in status if ":" in line)
    rss_kb = int(fields["VmRSS"].split()[0])
    threads = int(fields["Threads"])
    fds = len(os.listdir(f"/proc/{pid}/fd"))
    return rss_kb, fds, threads


def server_requests(metrics_text):
    return {(m, r, int(s)): int(n) for m, r, s, n in METRIC_LINE.findall(metrics_text)}


def parse_wrk(output):
    counts, failures, totals, socket_errors, summary = {}, {}, {}, {}, ""
    for line in output.splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "count":
            counts[(words[1], words[2], int(words[3]))] = int(words[4])
        elif words[0] == "failure":
            failures[f"{words[1]} {words[2]}"] = int(words[3])
        elif words[0] == "total":
            totals[words[1]] = int(words[2])
        elif words[0] == "socket_errors":
            socket_errors = {k: int(v) for k, v in (w.split("=") for w in words[1:])}
        elif words[0] == "summary":
            summary = " ".join(words[1:])
    return counts, failures, totals, socket_errors, summary


def windows(samples, seconds):
    """The first window after warm-up and the last window, each `warm` long:
    minute 1 and the last minute of a 10-minute run."""
    warm = min(60.0, seconds / 5)
    first = [s for s in samples if warm <= s[0] < 2 * warm]
    last = [s for s in samples if seconds - warm <= s[0] < seconds]
    return warm, first, last


def run_load(args, client, server, csv_path):
    wrk = subprocess.Popen(
        ["wrk", f"-t{args.connections}", f"-c{args.connections}", f"-d{args.seconds + 10}s", "--timeout", "60s",
         "-s", os.path.join(HERE, "soak.lua"), f"http://127.0.0.1:{args.port}", "--", args.map,
         str(args.seconds), str(args.delay_ms)],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    began = time.monotonic()
    samples, scrape_failures = [], 0
    with open(csv_path, "w") as csv:
        csv.write("elapsed_s,rss_kb,fds,threads,server_requests\n")
        while wrk.poll() is None and server.poll() is None:
            elapsed = time.monotonic() - began
            rss_kb, fds, threads = sample(server.pid)
            try:
                status, text = client.get("/metrics")
            except OSError:
                status, text = 0, ""
            if status != 200:
                scrape_failures += 1
            answered = sum(server_requests(text).values())
            samples.append((elapsed, rss_kb, fds, threads))
            csv.write(f"{elapsed:.1f},{rss_kb},{fds},{threads},{answered}\n")
            csv.flush()
            time.sleep(max(0.0, args.sample_s - (time.monotonic() - began - elapsed)))
    output = wrk.communicate()[0]
    return output, samples, scrape_failures, wrk.returncode


def check_flat(args, samples, failed):
    warm, first, last = windows(samples, args.seconds)
    if not first or not last:
        failed.append("too few samples for the flatness check (run longer or sample more often)")
        return
    rss_first = statistics.median(s[1] for s in first) / 1024
    rss_last = statistics.median(s[1] for s in last) / 1024
    fds_first = statistics.median(s[2] for s in first)
    fds_last = statistics.median(s[2] for s in last)
    rss_allowed = max(rss_first * args.rss_tolerance_pct / 100, args.rss_tolerance_mb)
    fd_allowed = args.fd_tolerance if args.fd_tolerance is not None else args.connections + 2
    print(f"RSS: first sample {samples[0][1] / 1024:.1f} MB, last {samples[-1][1] / 1024:.1f} MB; "
          f"median {rss_first:.1f} MB in [{warm:.0f} s, {2 * warm:.0f} s), {rss_last:.1f} MB in the last "
          f"{warm:.0f} s (growth {rss_last - rss_first:+.1f} MB, allowed {rss_allowed:.1f} MB); "
          f"max {max(s[1] for s in samples) / 1024:.1f} MB")
    print(f"fds: first sample {samples[0][2]}, last {samples[-1][2]}; median {fds_first:g} then {fds_last:g} "
          f"(growth {fds_last - fds_first:+g}, allowed {fd_allowed}); max {max(s[2] for s in samples)}; "
          f"threads {samples[0][3]} -> {samples[-1][3]}")
    if args.seconds < SHORTEST_FLATNESS_RUN_S:
        # Minute 0 is warm-up (13 MB idle to 28 MB in the 10-minute run), and
        # a shorter run's windows still sit inside it.
        print(f"flatness not checked: a run shorter than {SHORTEST_FLATNESS_RUN_S} s sees mostly the warm-up")
        return
    if rss_last - rss_first > rss_allowed:
        failed.append(f"RSS grew by {rss_last - rss_first:.1f} MB")
    if fds_last - fds_first > fd_allowed:
        failed.append(f"open fds grew by {fds_last - fds_first:g}")


def check_metrics(client_counts, server_counts, failed):
    keys = sorted(set(client_counts) | set(server_counts), key=lambda k: (k[1], k[0], k[2]))
    print(f"{'method':7} {'route':16} {'status':>6} {'client':>8} {'/metrics':>9}")
    for key in keys:
        sent, counted = client_counts.get(key, 0), server_counts.get(key, 0)
        mark = "" if sent == counted else "   MISMATCH"
        print(f"{key[0]:7} {key[1]:16} {key[2]:>6} {sent:>8} {counted:>9}{mark}")
    if client_counts != server_counts:
        failed.append("/metrics request counters differ from what the client sent")
    total = sum(client_counts.values())
    print(f"total: {total} requests sent, {sum(server_counts.values())} counted by /metrics")


def main():
    args = parse_args()
    binary = os.path.join(args.build, "gridsweep")
    if not shutil.which("wrk"):
        raise SystemExit("soak: wrk is not installed (apt-get install wrk; scripts/setup.sh does)")
    if not os.access(binary, os.X_OK):
        raise SystemExit(f"soak: no {binary}; build the gridsweep target first")
    csv_path = args.csv or os.path.join(args.build, "soak.csv")
    with tempfile.TemporaryDirectory(prefix="gridsweep-soak.") as work:
        log_path = os.path.join(work, "server.log")
        with open(log_path, "w") as log:
            server = subprocess.Popen(
                [binary, "serve", "--host", "127.0.0.1", "--port", str(args.port), "--data-dir",
                 os.path.join(work, "store"), "--workers", str(args.workers)], stdout=log, stderr=log)
        client = Client(args.port)
        failed = []
        try:
            wait_ready(client, server)
            print(f"soak: {args.seconds} s, {args.connections} connections, {args.delay_ms} ms between requests, "
                  f"map {os.path.basename(args.map)}, samples every {args.sample_s:g} s to {csv_path}")
            output, samples, scrape_failures, wrk_status = run_load(args, client, server, csv_path)
            if server.poll() is not None:
                failed.append(f"server exited with {server.returncode} during the soak")
            counts, failures, totals, socket_errors, summary = parse_wrk(output)
            if wrk_status != 0 or not counts:
                print(output)
                failed.append(f"wrk exited with {wrk_status} or printed no counts")
            # httplib counts a request after its answer is written; let the
            # last ones land before the final scrape.
            time.sleep(1)
            scrape_status, text = client.get("/metrics") if server.poll() is None else (0, "")
            final_scrape = ("GET", "/metrics", scrape_status)
            client.counts[final_scrape] -= 1
            expected = dict(counts)
            for key, n in client.counts.items():
                if n:
                    expected[key] = expected.get(key, 0) + n
            print(f"wrk: {summary}")
            print("async plans: " + ", ".join(f"{k} {v}" for k, v in sorted(totals.items())))
            print("socket errors: " + ", ".join(f"{k} {v}" for k, v in socket_errors.items()))
            for key, n in sorted(failures.items()):
                print(f"unexpected answer: {key} x{n}")
            if failures:
                failed.append(f"{sum(failures.values())} requests got an answer they should not")
            if any(socket_errors.values()):
                failed.append("socket errors")
            if totals.get("async_failed", 0):
                failed.append(f"{totals['async_failed']} async plans failed")
            if scrape_failures:
                failed.append(f"{scrape_failures} /metrics scrapes failed")
            check_flat(args, samples, failed)
            check_metrics(expected, server_requests(text), failed)
        finally:
            if server.poll() is None:
                server.send_signal(signal.SIGTERM)
                try:
                    server.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    server.kill()
                    server.wait()
        if server.returncode != 0 and not any("exited" in f for f in failed):
            failed.append(f"server exited with {server.returncode} on SIGTERM")
        if failed:
            print("server log tail:")
            with open(log_path) as log:
                print("".join(log.readlines()[-20:]), end="")
            print("SOAK FAILED: " + "; ".join(failed))
            sys.exit(1)
        print("soak passed")


if __name__ == "__main__":
    main()
