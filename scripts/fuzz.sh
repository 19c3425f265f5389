#!/usr/bin/env bash
# Fuzzes the request parser for a bounded time:  scripts/fuzz.sh BUILD_DIR SECONDS
# (scripts/fuzz.sh BUILD_DIR SECONDS pgm fuzzes the map decoders instead, from
# tests/fuzz/pgm_seeds and tests/fuzz/pgm_regressions.)
# Seeds: tests/fuzz/seeds (error cases), tests/fuzz/regressions (inputs that
# once broke the parser) and the benchmark maps in ../shared/bench/maps. An
# input that breaks it is copied into tests/fuzz/regressions/, where the
# `fuzz` ctest label replays it in every build from then on: commit it.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?build dir}
seconds=${2:-120}
target=${3:-plan_request}
case $target in
  plan_request) inputs=tests/fuzz/seeds regressions=tests/fuzz/regressions suffix= ;;
  pgm) inputs=tests/fuzz/pgm_seeds regressions=tests/fuzz/pgm_regressions suffix=-pgm ;;
  *) echo "fuzz: unknown target $target (plan_request or pgm)" >&2; exit 1 ;;
esac
fuzzer=$build/tests/fuzz/fuzz_$target
[ -x "$fuzzer" ] || { echo "fuzz: no $fuzzer (is gridsweep_api built?)" >&2; exit 1; }

corpus=$build/fuzz-corpus$suffix     # grows from run to run
seeds=$build/fuzz-seeds$suffix       # rebuilt every run from the sources above
artifacts=$build/fuzz-artifacts$suffix
rm -rf "$seeds" "$artifacts"
mkdir -p "$corpus" "$seeds" "$artifacts"
cp "$inputs"/* "$seeds"/
find "$regressions" -type f ! -name '.*' -exec cp {} "$seeds"/ \;
# Big maps would make every mutation slow and add no parser path.
maps=../shared/bench/maps
if [ "$target" != plan_request ]; then
  :
elif [ -d "$maps" ]; then
  find "$maps" -name '*.json' -size -64k -exec cp {} "$seeds"/ \;
else
  echo "fuzz: no $maps, seeding from tests/fuzz only"
fi

log=$build/fuzz$suffix.log
set +e
"$fuzzer" "$corpus" "$seeds" \
  -dict="tests/fuzz/$target.dict" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$artifacts/" -print_final_stats=1 >"$log" 2>&1
status=$?
set -e
# Progress lines are many and say little; the rest (stats, reports) is kept.
grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)' "$log" || true

found=$(find "$artifacts" -type f | wc -l)
if [ "$found" -gt 0 ]; then
  for f in "$artifacts"/*; do
    cp "$f" "$regressions"/
    echo "fuzz: kept $(basename "$f") in $regressions/ (commit it with the fix)"
  done
fi
[ "$status" -eq 0 ] && [ "$found" -eq 0 ] && echo "fuzz: $target: no crash, hang or leak in $seconds s"
[ "$status" -eq 0 ] && [ "$found" -eq 0 ]
