# The gateway of docker/compose.yaml: nginx from Debian's package, configured by docker/nginx.conf
# (mounted at /etc/nginx/nginx.conf; a copy of it is baked in as the default).
#
#   docker build -f docker/gateway.Dockerfile docker/
#   podman build --network host -f docker/gateway.Dockerfile --build-arg UAVPLAN_BASE=… docker/   # CI
ARG UAVPLAN_BASE=debian:bookworm-slim
FROM ${UAVPLAN_BASE}
RUN apt-get update && \
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends nginx && \
    rm -rf /var/lib/apt/lists/* /etc/nginx/sites-enabled/* && \
    ln -sf /dev/stdout /var/log/nginx/access.log && ln -sf /dev/stderr /var/log/nginx/error.log
COPY nginx.conf /etc/nginx/nginx.conf
EXPOSE 8080
# SIGQUIT: nginx finishes the requests in flight (event streams included) before it exits.
STOPSIGNAL SIGQUIT
CMD ["nginx", "-g", "daemon off;"]
