# gridsweep as a container: build and unit-test in one stage, run from a
# slim one that holds only the shared libraries, the binary and web/.
#
#   docker build -t gridsweep .
#   docker run --rm -p 8080:8080 -v gridsweep-data:/var/lib/gridsweep gridsweep
#
# Build stage ----------------------------------------------------------------
FROM docker.io/library/debian:bookworm-slim AS build
ARG DEBIAN_FRONTEND=noninteractive
# The apt caches are cache mounts, so a rebuild does not download again.
RUN --mount=type=cache,target=/var/cache/apt,sharing=locked \
    --mount=type=cache,target=/var/lib/apt/lists,sharing=locked \
    rm -f /etc/apt/apt.conf.d/docker-clean \
 && apt-get update \
 && apt-get install -y --no-install-recommends \
      g++ make cmake ccache pkg-config \
      libcpp-httplib-dev nlohmann-json3-dev libeigen3-dev libspdlog-dev libfmt-dev libsqlite3-dev libpq-dev \
      libgtest-dev libgmock-dev
# --build-arg UNIT_TESTS=0 skips the unit tests for a quicker image.
ARG UNIT_TESTS=1
WORKDIR /src
COPY . .
# ccache's folder is a cache mount too: an edit rebuilds only what it touched.
# Only the binary and the unit-test folders (ctest label unit) are built:
# the other suites need a browser or sockets and run outside the image.
RUN --mount=type=cache,target=/root/.cache/ccache \
    cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
 && cmake --build /build -j"$(nproc)" --target gridsweep \
 && for dir in tests/core tests/coverage tests/partition; do make -C "/build/$dir" -j"$(nproc)"; done \
 && if [ "$UNIT_TESTS" != 0 ]; then \
      GRIDSWEEP_PROPERTY_MAPS=20 ctest --test-dir /build -L '^unit$' --output-on-failure --no-tests=ignore -j"$(nproc)"; fi \
 && cmake --install /build --prefix /out/usr/local --strip
# The runtime stage installs the Debian packages that own the libraries the
# binary links, found here, so a new dependency cannot be forgotten there.
RUN ldd /out/usr/local/bin/gridsweep | awk '$2 == "=>" && $3 ~ /^\// {print $3}' \
  | while read -r lib; do dpkg-query -S "$lib" 2>/dev/null || dpkg-query -S "$(realpath "$lib")"; done \
  | cut -d: -f1 | sort -u > /out/runtime-packages \
 && cat /out/runtime-packages

# Runtime stage --------------------------------------------------------------
FROM docker.io/library/debian:bookworm-slim
ARG DEBIAN_FRONTEND=noninteractive
COPY --from=build /out/runtime-packages /tmp/runtime-packages
RUN apt-get update \
 && xargs -a /tmp/runtime-packages apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages \
 && groupadd --system --gid 10001 gridsweep \
 && useradd --system --uid 10001 --gid 10001 --home-dir /var/lib/gridsweep --shell /usr/sbin/nologin gridsweep \
 && install -d -o gridsweep -g gridsweep -m 0750 /var/lib/gridsweep
COPY --from=build /out/usr/local /usr/local
ENV GRIDSWEEP_HOST=0.0.0.0 \
    GRIDSWEEP_PORT=8080 \
    GRIDSWEEP_DATA_DIR=/var/lib/gridsweep
# Numeric, so that Kubernetes' runAsNonRoot can verify it without /etc/passwd.
USER 10001:10001
WORKDIR /var/lib/gridsweep
VOLUME ["/var/lib/gridsweep"]
EXPOSE 8080
# bash's /dev/tcp speaks enough HTTP/1.0 for a probe, so the image needs no curl.
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
  CMD ["bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/${GRIDSWEEP_PORT} && printf 'GET /healthz HTTP/1.0\\r\\nHost: localhost\\r\\n\\r\\n' >&3 && head -n 1 <&3 | grep -q ' 200 '"]
# Exec form: gridsweep is PID 1 and receives SIGTERM itself, to drain.
ENTRYPOINT ["gridsweep", "serve"]
