"""Runs `gridsweep plan -` as a child process and measures it; used by
anytime_curve.py and scale.py.

A run's CPU time and peak RSS come from os.wait4 on that one child (the
figures /usr/bin/time -v prints, without parsing its text), so a figure
never mixes two runs the way a RUSAGE_CHILDREN total would.
"""
import datetime
import hashlib
import json
import os
import shlex
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
EXIT_TIMEOUT = 3  # `gridsweep help plan`: the plan missed options.timeout_ms (504)


@dataclass
class PlanRun:
    exit_code: int
    wall_s: float
    cpu_s: float
    max_rss_mb: float
    response: dict = field(default_factory=dict)  # the response, or the problem document on failure

    @property
    def ok(self):
        return self.exit_code == 0

    @property
    def timed_out(self):
        return self.exit_code == EXIT_TIMEOUT

    @property
    def metrics(self):
        return self.response.get("metrics", {}) if self.ok else {}

    def llp_ratio(self):
        m = self.metrics
        if not m.get("lower_bound"):
            return None
        return m["llp"] / m["lower_bound"]

    def refused_field(self, pointer):
        """True when the binary answered 422 because `pointer` is not a field it knows."""
        if self.exit_code != 2 or self.response.get("status") != 422:
            return False
        return any(e.get("path") == pointer for e in self.response.get("errors", []))


def load_request(path):
    with open(path) as f:
        return json.load(f)


def with_options(request, **options):
    """A copy of request whose options hold the given fields as well."""
    copy = dict(request)
    copy["options"] = dict(request.get("options", {}), **options)
    return copy


def _parse_json(raw):
    try:
        value = json.loads(raw) if raw.strip() else {}
    except json.JSONDecodeError:
        return {"unparsed": raw[:500].decode(errors="replace")}
    return value if isinstance(value, dict) else {}


def run_plan(binary, request, kill_after_s=None):
    """Plans request with `binary plan -`, one child at a time.

    The request goes through a temporary file on stdin and the answer into
    another, so that megabytes of map and plan cannot fill a pipe while we
    wait on the child. kill_after_s guards against a binary that ignores its
    deadline; the binary's own timeout_ms is what a run is meant to hit.
    """
    with tempfile.TemporaryFile() as stdin, tempfile.TemporaryFile() as stdout, \
            tempfile.TemporaryFile() as stderr:
        stdin.write(json.dumps(request, separators=(",", ":")).encode())
        stdin.seek(0)
        start = time.monotonic()
        child = subprocess.Popen([binary, "plan", "-"], stdin=stdin, stdout=stdout, stderr=stderr)
        guard = None
        if kill_after_s:
            guard = threading.Timer(kill_after_s, child.kill)
            guard.start()
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.monotonic() - start
        child.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        if guard:
            guard.cancel()
        stdout.seek(0)
        stderr.seek(0)
        answer = stdout.read() if child.returncode == 0 else stderr.read()
    return PlanRun(exit_code=child.returncode, wall_s=wall, cpu_s=usage.ru_utime + usage.ru_stime,
                   max_rss_mb=usage.ru_maxrss / 1024.0, response=_parse_json(answer))


def _command_output(argv, cwd=None):
    try:
        done = subprocess.run(argv, capture_output=True, text=True, cwd=cwd, check=False)
    except OSError as e:
        return "unavailable (%s)" % e
    return done.stdout.strip() or done.stderr.strip()


def _file_sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


@dataclass
class Provenance:
    """Where a result file's figures come from, written at its top."""
    command: str
    binary: str
    version: str
    binary_sha256: str
    repo_head: str
    nproc: int
    load_average: str
    started_utc: str

    def markdown_lines(self):
        return [
            "- command: `%s`" % self.command,
            "- binary: `%s`, `--version`: `%s`, sha256 `%s`" % (self.binary, self.version,
                                                                 self.binary_sha256[:16]),
            "- `git rev-parse HEAD` of the repository running the script: `%s`" % self.repo_head,
            "- machine: `nproc` %d, load average at start %s" % (self.nproc, self.load_average),
            "- started: %s UTC" % self.started_utc,
        ]

    def label(self):
        """One line that names the binary, for a figure's caption."""
        return "%s (sha256 %s), %s UTC" % (self.version, self.binary_sha256[:10], self.started_utc)


def provenance(binary):
    with open("/proc/loadavg") as f:
        load = " ".join(f.read().split()[:3])
    return Provenance(
        command=" ".join(shlex.quote(a) for a in sys.argv),
        binary=binary,
        version=_command_output([binary, "--version"]),
        binary_sha256=_file_sha256(binary),
        repo_head=_command_output(["git", "rev-parse", "HEAD"], cwd=HERE),
        nproc=len(os.sched_getaffinity(0)),  # what `nproc` prints
        load_average=load,
        started_utc=datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
    )


def default_prefix(kind):
    """bench/results/<YYYY-MM-DD>-<kind>, the day in UTC."""
    day = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    return os.path.join(RESULTS, "%s-%s" % (day, kind))


def request_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines.extend("| " + " | ".join(str(c) for c in row) + " |" for row in rows)
    return lines
