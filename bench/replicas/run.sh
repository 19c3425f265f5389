#!/usr/bin/env bash
# Plans per second and p99 with 1, 2 and 3 replicas on one PostgreSQL
# database, against one replica on SQLite; then the store's cost per plan
# (a 4x4 map, so planning costs next to nothing and the store dominates).
#
#   bench/replicas/run.sh BUILD_DIR SECONDS MAP.json
#
# Every replica runs --workers 1 --max-threads 1; one wrk per replica, as
# there is no load balancer here, with 4 connections each; the plans/s of
# the replicas add up, the p99 is the worst replica's. PostgreSQL runs from
# /usr/lib/postgresql/15/bin in a temporary directory (as nobody when root).
set -euo pipefail
build=${1:-build}
seconds=${2:-20}
map=${3:-/work/shared/bench/maps/paper-a-1.json}
here=$(cd "$(dirname "$0")" && pwd)
lua="$here/../load/post_plan.lua"
bin=/usr/lib/postgresql/15/bin
tmp=$(mktemp -d /tmp/gridsweep-bench-XXXXXX)
as=()
if [ "$(id -u)" -eq 0 ]; then chown nobody "$tmp"; as=(runuser -u nobody --); fi
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  "${as[@]}" "$bin/pg_ctl" -D "$tmp/pg" -m immediate stop >/dev/null 2>&1 || true
  rm -rf "$tmp"
}
trap cleanup EXIT
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }

# PG_SETTINGS adds server settings, e.g. "-c synchronous_commit=off" to see
# what the commit's flush costs.
pg_settings=${PG_SETTINGS:-}
export PGOPTIONS="-c client_min_messages=warning"
pg_port=$(free_port)
"${as[@]}" "$bin/initdb" -D "$tmp/pg" -U gridsweep --auth=trust -E UTF8 --locale=C >/dev/null
"${as[@]}" "$bin/pg_ctl" -D "$tmp/pg" -l "$tmp/pg.log" -w \
  -o "-p $pg_port -k $tmp -c listen_addresses=127.0.0.1 $pg_settings" start >/dev/null
uri="postgresql://gridsweep@127.0.0.1:$pg_port/postgres"

# start_replicas N STORE: N servers, their ports in $ports
start_replicas() {
  ports=()
  local i port
  for ((i = 0; i < $1; i++)); do
    port=$(free_port)
    "$build/gridsweep" serve --host 127.0.0.1 --port "$port" --workers 1 --max-threads 1 --queue 256 \
      --store "$2" >"$tmp/serve-$port.log" 2>&1 &
    pids+=($!)
    ports+=("$port")
  done
  for port in "${ports[@]}"; do
    for _ in $(seq 100); do curl -sf "127.0.0.1:$port/readyz" >/dev/null && break; sleep 0.1; done
  done
}
stop_replicas() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  pids=()
}
# load LABEL BODY CONNECTIONS: one wrk per replica at once, summed
load() {
  local port out=() loaders=()
  for port in "${ports[@]}"; do
    wrk -t1 -c"$3" -d"${seconds}s" --timeout 120s --latency -s "$lua" \
      "http://127.0.0.1:$port/v1/plans" -- "$2" >"$tmp/wrk-$port.txt" &
    loaders+=($!)
    out+=("$tmp/wrk-$port.txt")
  done
  wait "${loaders[@]}"
  awk -v label="$1" '/^plans\/s/ {rate += $2; if ($7 > p99) p99 = $7; errors += $12 + $15}
    END {printf "%-28s plans/s %6.1f  worst p99 %8.1f ms  non-2xx+socket errors %d\n", label, rate, p99, errors}' "${out[@]}"
}

echo "commit $(git -C "$here" rev-parse --short HEAD), PG_SETTINGS='$pg_settings', $(nproc) cores, load average $(cut -d' ' -f1 /proc/loadavg), map $map, ${seconds}s"
start_replicas 1 "$tmp/plans.sqlite3"; load "SQLite, 1 replica" "$map" 4; stop_replicas
for n in 1 2 3; do
  psql_reset=$("${as[@]}" "$bin/psql" -h 127.0.0.1 -p "$pg_port" -U gridsweep -d postgres -qAtc \
    'DROP TABLE IF EXISTS plans, idempotency_keys, gridsweep_schema_version' 2>&1 || true)
  [ -z "$psql_reset" ] || echo "$psql_reset"
  start_replicas "$n" "$uri"; load "PostgreSQL, $n replica(s)" "$map" 4; stop_replicas
done
tiny="$tmp/tiny.json"
printf '{"map":{"rows":4,"cols":4,"cells":["....","....","....","...."]},"robots":[{"id":"r1","start":[0,0]}]}' >"$tiny"
start_replicas 1 "$tmp/tiny.sqlite3"; load "store cost: SQLite, c=1" "$tiny" 1; stop_replicas
start_replicas 1 "$uri"; load "store cost: PostgreSQL, c=1" "$tiny" 1; stop_replicas
