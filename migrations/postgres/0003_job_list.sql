-- uavplan, PostgreSQL, version 3: the job list (GET /v1/plans). Each tenant's jobs newest first
-- through an index, with the algorithm, seed and result summary the list shows; rows stored before
-- this version have none (their request and result tell).
ALTER TABLE jobs ADD COLUMN algorithm text;
ALTER TABLE jobs ADD COLUMN seed bigint;
ALTER TABLE jobs ADD COLUMN summary text;
CREATE INDEX jobs_by_owner ON jobs ((coalesce(owner, '')), submitted_at_ms, id);
