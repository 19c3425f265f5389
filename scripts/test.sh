#!/usr/bin/env bash
# Runs every test gridsweep has, fastest first, and exits non-zero if any
# stage fails. Each stage prints its duration; the last lines sum them up.
#
#   ./scripts/test.sh                          everything
#   GRIDSWEEP_TEST_STAGES="fast asan" ./...    only these stages (setup always runs)
#   GRIDSWEEP_FUZZ_SECONDS=300 ./...           fuzz longer (default 120)
#   GRIDSWEEP_SOAK=1 ./...                     also the 10-minute soak (not run by default)
#   GRIDSWEEP_SOAK_SECONDS=120 ./...           a shorter soak
#
# The sanitized runs cap the generated-map property tests at 25 maps
# (GRIDSWEEP_PROPERTY_MAPS): they look for memory faults there, and the full
# counts run in the fast stage.
#
# Stages: fast (ctest in build/, all labels but container), asan (ASan+UBSan:
# unit, api, server, fuzz), tsan (ThreadSanitizer: server, refine threads), fuzz (libFuzzer on
# the request parser and the map decoders), format (clang-format), tidy (clang-tidy), container
# (builds and runs the image). A label with no tests yet is skipped, not failed.
# Optional: soak (bench/load/soak.py on build/: RSS, fds, /metrics under load).
set -uo pipefail
cd "$(dirname "$0")/.."
# Paths under the checkout are hashed relative to it, so a clean clone at a
# new path (as CI makes) still hits the compiler cache of earlier runs.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
source scripts/lib/stages.sh
source scripts/lib/sources.sh

all_stages="fast asan tsan fuzz format tidy container"
wanted_stages=${GRIDSWEEP_TEST_STAGES:-$all_stages}
# The soak takes 10 minutes of wall time, so only a request adds it.
optional_stages="soak"
[ "${GRIDSWEEP_SOAK:-0}" = 1 ] && wanted_stages="$wanted_stages soak"
jobs=$(nproc)
ctest_jobs=${GRIDSWEEP_CTEST_JOBS:-$jobs}
fuzz_seconds=${GRIDSWEEP_FUZZ_SECONDS:-120}

# The sanitizers stop at the first report, so that a finding fails its test.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The TSan suppressions cover only Debian's uninstrumented cpp-httplib
# library (tests/server/tsan.supp says why).
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/server/tsan.supp}

# Configures a build dir once; later builds re-run CMake when needed.
configure() {
  local dir=$1
  shift
  # As in setup.sh: a cache without TargetDirectories.txt is a failed configure.
  [ -f "$dir/CMakeFiles/TargetDirectories.txt" ] && return 0
  cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache "$@"
}

# Sanitized builds compile only the test folders they run (and what those
# link), not the browser, CLI or benchmark suites: a full build each would
# cost minutes. A test folder is named after its area, as tests/ lays out.
build_test_folders() {
  local dir=$1 area
  shift
  cmake --build "$dir" -j"$jobs" --target gridsweep || return
  for area in "$@"; do
    [ -f "$dir/tests/$area/Makefile" ] || continue
    make -C "$dir/tests/$area" -j"$jobs" --no-print-directory || return
  done
}

run_ctest() {
  local dir=$1
  shift
  ctest --test-dir "$dir" --output-on-failure --no-tests=ignore -j "$ctest_jobs" "$@"
}

stage_fast() {
  cmake --build build -j"$jobs" && run_ctest build -LE '^container$'
}

stage_asan() {
  configure build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 \
    -DGRIDSWEEP_SANITIZE=address,undefined &&
    build_test_folders build-asan support core coverage partition refine lanes api maps export server fuzz &&
    GRIDSWEEP_PROPERTY_MAPS=25 run_ctest build-asan -L '^(unit|api|server|fuzz)$'
}

stage_tsan() {
  configure build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 -DGRIDSWEEP_SANITIZE=thread &&
    build_test_folders build-tsan server refine &&
    # The child-process drain test needs a real 300x300 plan to finish inside
    # its 60 s deadline, which TSan's slowdown breaks (504); it runs in the
    # fast and asan stages.
    run_ctest build-tsan -L '^server$' -E 'SigtermDrainsInFlightWorkAndExitsZero' &&
    # The refinement's batches on several threads (options.threads).
    run_ctest build-tsan -R '^(RefineThreads|RunInOrder)\.'
}

stage_fuzz() {
  configure build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGRIDSWEEP_SANITIZE=address,undefined -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link \
    -DGRIDSWEEP_FUZZ=ON &&
    cmake --build build-fuzz -j"$jobs" --target fuzz_plan_request fuzz_pgm &&
    # The two targets share the stage's time, so the stage does not grow.
    scripts/fuzz.sh build-fuzz $((fuzz_seconds / 2)) plan_request &&
    scripts/fuzz.sh build-fuzz $((fuzz_seconds - fuzz_seconds / 2)) pgm
}

# Names the files that differ; scripts/format.sh rewrites them.
stage_format() {
  local file unformatted=0
  while read -r file; do
    if ! clang-format --dry-run --Werror "$file" >/dev/null 2>&1; then
      echo "not clang-formatted: $file"
      unformatted=$((unformatted + 1))
    fi
  done < <(cpp_sources)
  [ "$unformatted" -eq 0 ] || echo "$unformatted files differ from .clang-format: run scripts/format.sh"
  [ "$unformatted" -eq 0 ]
}

# clang-tidy reads the compile commands of the Release build; our own
# translation units only (tests lean on gtest macros the naming rules dislike).
# Debian's run-clang-tidy 14 has no -warnings-as-errors flag, so the findings
# are counted from its (coloured) output, and any finding fails the stage.
stage_tidy() {
  local log=build/clang-tidy.log
  run-clang-tidy -quiet -p build -j "$jobs" \
    "$PWD/(core|api|server|bench|tests/fuzz)/.*\\.cpp\$" >"$log" 2>&1
  local status=$?
  sed -i 's/\x1b\[[0-9;]*m//g' "$log"
  # Drop the per-file counts of suppressed warnings in system headers.
  grep -vE '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$|^Suppressed [0-9]+ warnings|^Use -header-filter=' "$log"
  local findings
  findings=$(grep -cE ': (warning|error): ' "$log")
  echo "clang-tidy: $findings findings"
  [ "$status" -eq 0 ] && [ "$findings" -eq 0 ]
}

stage_container() {
  run_ctest build -L '^container$'
}

stage_soak() {
  cmake --build build -j"$jobs" --target gridsweep &&
    bench/load/soak.py --build build --seconds "${GRIDSWEEP_SOAK_SECONDS:-600}"
}

run_stage setup ./scripts/setup.sh || { print_summary; exit 1; }
for name in $all_stages $optional_stages; do
  case " $wanted_stages " in
    *" $name "*) run_stage "$name" "stage_$name" ;;
  esac
done
print_summary
