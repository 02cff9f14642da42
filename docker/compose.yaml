# docker compose -f docker/compose.yaml up --build
services:
  uavplan:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "8080:8080"
    environment:
      UAVPLAN_BIND: "0.0.0.0:8080"
      UAVPLAN_WORKERS: "0"          # 0 = one per core
      UAVPLAN_QUEUE_CAPACITY: "64"
      UAVPLAN_JOB_TIMEOUT_S: "60"
    volumes:
      - uavplan-data:/data           # the SQLite job store survives container restarts
    stop_grace_period: 30s           # > shutdown_grace_s, so running jobs can finish on SIGTERM
    restart: unless-stopped

volumes:
  uavplan-data:
