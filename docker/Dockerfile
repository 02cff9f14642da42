# The uavplan service image (docker/README.md says how to build it, both ways).
#
#   docker build -f docker/Dockerfile .                     # builds the binary in rust:1-bookworm
#   podman build -f docker/Dockerfile --build-arg UAVPLAN_BINARY=prebuilt DIR
#       # no Rust image: DIR holds `uavplan` (a release binary built on Debian bookworm or older
#       # glibc) and config/default.toml; this is how CI builds it (tests/containers/lib.sh)
#
# Build arguments:
#   UAVPLAN_BINARY     builder (default) or prebuilt: the stage the binary is copied from
#   UAVPLAN_BASE       the runtime base, debian:bookworm-slim by default (CI: the same packages,
#                      made with mmdebstrap, since it pulls from no registry)
#   UAVPLAN_RUSTFLAGS  builder only: e.g. "-C target-cpu=x86-64" for a CPU older than x86-64-v3
ARG UAVPLAN_BASE=debian:bookworm-slim
ARG UAVPLAN_BINARY=builder

FROM rust:1-bookworm AS builder
WORKDIR /app
COPY Cargo.toml Cargo.lock ./
# x86-64 images target x86-64-v3 (.cargo/config.toml; AVX2 hosts). For an older CPU:
#   docker build --build-arg UAVPLAN_RUSTFLAGS="-C target-cpu=x86-64" -f docker/Dockerfile .
# (arm64 images are unaffected: the setting is for x86_64 only).
COPY .cargo ./.cargo
ARG UAVPLAN_RUSTFLAGS=
COPY src ./src
# the layers below the service (docs/design.md, "Layout")
COPY crates ./crates
COPY examples ./examples
COPY openapi ./openapi
COPY config ./config
COPY migrations ./migrations
# The same command .ci/run runs; the debug info (73 MB of the 99 MB) stays out of the image, the
# symbols stay (a panic's backtrace names its functions).
RUN if [ -n "$UAVPLAN_RUSTFLAGS" ]; then export RUSTFLAGS="$UAVPLAN_RUSTFLAGS"; fi; \
    cargo build --release --locked --bin uavplan && \
    mkdir -p /out/config && cp config/default.toml /out/config/ && \
    objcopy --strip-debug target/release/uavplan /out/uavplan

# A binary built outside, from the build context (CI's: `objcopy --strip-debug` of the
# target/release/uavplan it built and tested). Not built unless UAVPLAN_BINARY=prebuilt.
FROM scratch AS prebuilt
COPY uavplan /out/uavplan
COPY config/default.toml /out/config/default.toml

FROM ${UAVPLAN_BINARY} AS binary

FROM ${UAVPLAN_BASE} AS runtime
RUN groupadd --gid 10001 uavplan && \
    useradd --uid 10001 --gid 10001 --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin uavplan && \
    mkdir /data && chown 10001:10001 /data && chmod 0700 /data
COPY --from=binary /out/uavplan /usr/local/bin/uavplan
COPY --from=binary /out/config/default.toml /etc/uavplan/default.toml
# Containers listen on all interfaces; everything else is the embedded default, overridable by
# UAVPLAN_* vars. The HEALTHCHECK probes the port of UAVPLAN_BIND (`uavplan healthcheck` without an
# address), so a container given another port stays healthy.
ENV UAVPLAN_BIND=0.0.0.0:8080 \
    UAVPLAN_LOG_FORMAT=json \
    UAVPLAN_DATA_DIR=/data
# The SQLite job store (the default store); unused with store = "postgres". Writable also under
# --read-only, with /tmp (tests/containers/image.sh runs it so).
VOLUME ["/data"]
EXPOSE 8080
USER 10001:10001
# SIGTERM drains: running jobs get shutdown_grace_s (20 s) to finish, the rest go back to the queue.
# Give the container a stop timeout above it (docker/podman `--stop-timeout 30`, compose
# `stop_grace_period: 30s`, Kubernetes terminationGracePeriodSeconds: deploy/k8s/deployment.yaml).
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s --retries=3 CMD ["/usr/local/bin/uavplan", "healthcheck"]
ENTRYPOINT ["/usr/local/bin/uavplan"]
CMD ["serve"]
