-- uavplan, PostgreSQL, version 2: stored terrains (POST /v1/terrains) shared by every replica, and
-- the per-key submit rate buckets (rate_limit_per_minute across replicas).
--
-- A terrain row is one tenant's record of one DEM file; `id` is the file's content hash (SHA-256 of
-- the bytes and of the crs given for an ASCII grid), so every copy of an id is the same file. The
-- file is kept as bytea, not as a large object: files are at most max_terrain_bytes (64 MiB by
-- default, bytea holds up to 1 GiB), the service always reads a file whole (the DEM parser needs all
-- of it), and a bytea value is TOASTed out of line, goes with its row on DELETE, is copied by
-- pg_dump and streaming replication like any column, and needs no lo_unlink/vacuumlo bookkeeping
-- against orphaned objects. Large objects would only pay off for streaming partial reads, which the
-- service never does.
--
-- Deletion is soft: `deleted_at` set, the row leaves every per-tenant read and the quota at once,
-- but `file_any` (jobs accepted over the terrain) reads it until it is purged, job_ttl_s later.
CREATE SEQUENCE terrains_upload_seq;
CREATE TABLE terrains (
    owner       text NOT NULL,
    id          text NOT NULL,
    meta        text NOT NULL,
    file        bytea NOT NULL,
    bytes       bigint NOT NULL CHECK (bytes >= 0),
    upload_seq  bigint NOT NULL DEFAULT nextval('terrains_upload_seq'),
    created_at  timestamptz NOT NULL DEFAULT now(),
    deleted_at  timestamptz,
    PRIMARY KEY (owner, id)
);
CREATE INDEX terrains_by_id ON terrains (id);
CREATE INDEX terrains_live ON terrains (owner, upload_seq) WHERE deleted_at IS NULL;
CREATE INDEX terrains_deleted ON terrains (deleted_at) WHERE deleted_at IS NOT NULL;

-- Token buckets of rate_limit_per_minute, one row per API-key tenant or client address; idle rows
-- (full again) are pruned. fillfactor leaves room for HOT updates of these hot rows.
CREATE TABLE rate_buckets (
    key         text PRIMARY KEY,
    tokens      double precision NOT NULL,
    allowed     boolean NOT NULL,
    updated_at  timestamptz NOT NULL
) WITH (fillfactor = 50);
