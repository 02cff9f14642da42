-- uavplan job store, PostgreSQL, version 1: the jobs table (queue, leases, results, idempotency keys).
-- Applied at start-up under an advisory lock; the version is recorded in uavplan_migrations.
-- Other stored objects (e.g. terrains) get their own tables in later migrations.
CREATE TABLE jobs (
    id                text PRIMARY KEY,
    owner             text,
    request           text NOT NULL,
    idempotency_key   text,
    fingerprint       bigint,
    status            text NOT NULL CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
    attempts          integer NOT NULL DEFAULT 1,
    seq               bigint NOT NULL DEFAULT 1,
    status_seq        bigint NOT NULL DEFAULT 1,
    progress_seq      bigint NOT NULL DEFAULT 1,
    progress          text NOT NULL,
    result            text,
    error             text,
    cancel_requested  boolean NOT NULL DEFAULT false,
    submitted_at_ms   double precision NOT NULL,
    started_at_ms     double precision,
    finished_at_ms    double precision,
    lease_owner       text,
    lease_expires_at  timestamptz
);
CREATE UNIQUE INDEX jobs_idempotency ON jobs ((coalesce(owner, '')), idempotency_key)
    WHERE idempotency_key IS NOT NULL;
CREATE INDEX jobs_queue ON jobs (submitted_at_ms, id) WHERE status = 'queued';
CREATE INDEX jobs_leases ON jobs (lease_expires_at) WHERE status = 'running';
CREATE INDEX jobs_finished ON jobs (finished_at_ms) WHERE finished_at_ms IS NOT NULL;
