# Multi-stage build of the uavplan service. CI cannot run Docker; it runs the same
# `cargo build --release --locked --bin uavplan` as the builder stage below (see .ci/run).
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
RUN if [ -n "$UAVPLAN_RUSTFLAGS" ]; then export RUSTFLAGS="$UAVPLAN_RUSTFLAGS"; fi; \
    cargo build --release --locked --bin uavplan

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home uavplan && mkdir /data && chown 10001 /data
COPY --from=builder /app/target/release/uavplan /usr/local/bin/uavplan
COPY config/default.toml /etc/uavplan/default.toml
# Containers listen on all interfaces; everything else is the embedded default, overridable by UAVPLAN_* vars.
ENV UAVPLAN_BIND=0.0.0.0:8080 \
    UAVPLAN_LOG_FORMAT=json \
    UAVPLAN_DATA_DIR=/data
VOLUME ["/data"]
EXPOSE 8080
USER 10001
HEALTHCHECK --interval=30s --timeout=3s --start-period=5s CMD ["/usr/local/bin/uavplan", "healthcheck", "127.0.0.1:8080"]
ENTRYPOINT ["/usr/local/bin/uavplan"]
CMD ["serve"]
