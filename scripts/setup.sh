#!/usr/bin/env bash
# Makes a Debian bookworm machine ready to build, run and test gridsweep, then
# builds the Release binary build/gridsweep. Installs only what is missing, so a
# second run costs a couple of seconds.
#
#   ./scripts/setup.sh            install + build
#   GRIDSWEEP_SETUP_BUILD=0 ...   install only
set -euo pipefail
cd "$(dirname "$0")/.."
# As in test.sh: a clone at a new path still hits the compiler cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"

# Debian packages: the compiler and libraries, the quality tools (clang's
# libFuzzer and sanitizer runtimes live in libclang-rt-14-dev), Chromium for
# the browser tests, wrk for load runs, buildah and debootstrap for the
# container test, python3 for the bench's turn bound and its test; libpq-dev
# for the PostgreSQL plan store and postgresql for its tests (ctest -L
# postgres starts its own server with initdb and pg_ctl).
packages=(
  build-essential cmake ccache pkg-config git ca-certificates curl python3
  libcpp-httplib-dev nlohmann-json3-dev libeigen3-dev libspdlog-dev libfmt-dev libsqlite3-dev libpq-dev
  postgresql
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-format clang-tidy libclang-rt-14-dev
  chromium wrk buildah debootstrap
)
# A working Node.js (Debian's or another vendor's) is kept: installing
# Debian's npm beside a vendor's node would fight over the same files.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

log() { printf 'setup: %s\n' "$*"; }

# dpkg-query exits 1 when it has never heard of a package, which is the
# normal case on a fresh machine: that must not end the function (set -e and
# pipefail would, and an empty list would read as "all present").
missing_packages() {
  local installed
  installed=$({ dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${packages[@]}" 2>/dev/null || true; } |
    awk '$2 == "installed" {print $1}')
  local p
  for p in "${packages[@]}"; do
    grep -qxF "$p" <<<"$installed" || printf '%s\n' "$p"
  done
}

as_root() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$@"
  else
    log "need root to run: $*" >&2
    exit 1
  fi
}

install_packages() {
  # Not `mapfile < <(...)`: a process substitution would hide a failure of
  # missing_packages, and a failed check must stop the setup, not skip it.
  local list missing
  list=$(missing_packages)
  mapfile -t missing <<<"$list"
  [ -z "$list" ] && missing=()
  if [ "${#missing[@]}" -eq 0 ]; then
    log "Debian packages: all present"
    return
  fi
  log "installing: ${missing[*]}"
  # Other engineers' apt runs may hold the lock for a while; wait for it.
  local apt=(env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 -y -q)
  as_root "${apt[@]}" update
  as_root "${apt[@]}" install --no-install-recommends "${missing[@]}"
  # The PostgreSQL tests start a server of their own. Debian makes a "main"
  # cluster and starts it when it installs the server; the quick start needs
  # no database server running, so the cluster this install made goes again.
  if printf '%s\n' "${missing[@]}" | grep -qx postgresql && command -v pg_lsclusters >/dev/null 2>&1; then
    local version
    for version in $(pg_lsclusters -h | awk '$2 == "main" {print $1}'); do
      as_root pg_dropcluster --stop "$version" main
    done
  fi
}

# npm ci is slow even when nothing changed, so it runs only when the manifest
# or the lock file differs from what node_modules was installed from. Each
# folder is one test suite's tools: tests/web the browser tests, tests/contract
# the OpenAPI lint and JSON Schema checks.
install_node_packages() {
  local dir
  for dir in tests/web tests/contract; do
    install_node_folder "$dir"
  done
}

install_node_folder() {
  local dir=$1
  [ -f "$dir/package.json" ] || return 0
  local stamp="$dir/node_modules/.gridsweep-installed"
  local want
  want=$(cat "$dir/package.json" "$dir/package-lock.json" 2>/dev/null | sha256sum | cut -d' ' -f1)
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    log "npm packages in $dir: up to date"
    return
  fi
  log "npm packages in $dir: installing"
  local npm_flags=(--no-audit --no-fund --loglevel=error)
  if [ -f "$dir/package-lock.json" ]; then
    (cd "$dir" && npm ci "${npm_flags[@]}")
  else
    (cd "$dir" && npm install "${npm_flags[@]}")
  fi
  want=$(cat "$dir/package.json" "$dir/package-lock.json" 2>/dev/null | sha256sum | cut -d' ' -f1)
  printf '%s\n' "$want" >"$stamp"
}

cache_value() {
  sed -n "s/^$1:[A-Z]*=//p" build/CMakeCache.txt 2>/dev/null
}

# Configures build/ once (Release, tests on: scripts/test.sh runs them from
# here); later builds re-run CMake by themselves when a CMakeLists.txt changes.
# Only the binary is built here; test.sh builds the rest.
build_release() {
  # TargetDirectories.txt is written only when generation finished: a configure
  # that failed (a library missing) leaves a cache but no build files.
  if [ "$(cache_value CMAKE_BUILD_TYPE)" != Release ] || [ "$(cache_value BUILD_TESTING)" != ON ] ||
    [ ! -f build/CMakeFiles/TargetDirectories.txt ]; then
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  fi
  # Not `cmake | grep -q`: grep stops at the first match, cmake then dies of
  # SIGPIPE, and pipefail reads the pipe as "no such target".
  local targets
  targets=$(cmake --build build --target help)
  if grep -qE '^\.\.\. gridsweep$' <<<"$targets"; then
    cmake --build build -j"$(nproc)" --target gridsweep
    log "built build/gridsweep"
  else
    log "no gridsweep target yet (server/main.cpp): building the libraries"
    cmake --build build -j"$(nproc)"
  fi
}

install_packages
install_node_packages
if [ "${GRIDSWEEP_SETUP_BUILD:-1}" != 0 ]; then
  build_release
fi
