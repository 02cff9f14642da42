# Three stateless replicas on one PostgreSQL behind an nginx gateway (round-robin):
#   docker compose -f docker/compose.yaml up --build        → http://localhost:8080
# One replica with the embedded SQLite store instead:
#   docker compose -f docker/compose.yaml --profile single up --build uavplan-single
# tests/containers/gateway.sh runs the same images, the same nginx.conf and the same settings on
# host networking (docker/README.md says what differs there, and why).
x-replica: &replica
  build:
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    UAVPLAN_BIND: "0.0.0.0:8080"
    UAVPLAN_WORKERS: "0"              # 0 = one per core
    UAVPLAN_QUEUE_CAPACITY: "256"     # cluster-wide: queued jobs in the database
    UAVPLAN_JOB_TIMEOUT_S: "60"
    UAVPLAN_STORE: "postgres"
    UAVPLAN_DATABASE_URL: "postgres://uavplan:uavplan@postgres:5432/uavplan"
    UAVPLAN_LEASE_S: "10"             # a dead replica's jobs run elsewhere ~10 s after its last heartbeat
  read_only: true                     # a replica on PostgreSQL writes nothing but temporary files
  tmpfs: [/tmp]
  depends_on:
    postgres:
      condition: service_healthy
  stop_grace_period: 30s              # > shutdown_grace_s: running jobs finish (or go back to the queue)
  restart: unless-stopped

services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: uavplan
      POSTGRES_PASSWORD: uavplan
      POSTGRES_DB: uavplan
    volumes:
      - uavplan-pg:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "uavplan"]
      interval: 2s
      timeout: 3s
      retries: 30
    restart: unless-stopped

  uavplan-1: *replica
  uavplan-2: *replica
  uavplan-3: *replica

  gateway:
    build:
      context: .
      dockerfile: gateway.Dockerfile  # nginx from Debian's package
    ports:
      - "8080:8080"
    volumes:
      - ./nginx.conf:/etc/nginx/nginx.conf:ro
    depends_on: [uavplan-1, uavplan-2, uavplan-3]
    restart: unless-stopped

  uavplan-single:
    profiles: ["single"]
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "8081:8080"
    environment:
      UAVPLAN_BIND: "0.0.0.0:8080"
    volumes:
      - uavplan-data:/data            # the SQLite job store survives container restarts
    stop_grace_period: 30s
    restart: unless-stopped

volumes:
  uavplan-pg:
  uavplan-data:
