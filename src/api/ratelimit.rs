//! Per-client token buckets for submits: `rate_limit_per_minute` tokens a minute, `rate_limit_burst`
//! at most; an empty bucket answers 429 with `Retry-After`. Keyed by the API key's tenant when auth is
//! on, else by the client address. Idle buckets are dropped so memory stays bounded.
//!
//! With `store = "postgres"` the buckets live in the shared database (table `rate_buckets`, one
//! upsert per submit in the database's clock), so the limit holds for the whole service, however
//! many replicas the gateway spreads a client over: the limit an operator configures means the
//! same with 1 or N replicas. If the database does not answer, the replica falls back to its own
//! in-memory bucket (the submit itself then fails with 503 anyway).

use deadpool_postgres::Pool;
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// A set of token buckets.
pub struct RateLimiter {
    per_second: f64,
    burst: f64,
    buckets: Mutex<HashMap<String, (f64, Instant)>>,
    /// The shared database (`store = "postgres"`), if any.
    db: Option<Pool>,
    checks: AtomicU64,
}

/// One token bucket step in the database: refill by elapsed time, take a token if there is one.
const TAKE: &str = "INSERT INTO rate_buckets AS b (key, tokens, allowed, updated_at) VALUES ($1::text, $2::float8 - 1, true, now())
    ON CONFLICT (key) DO UPDATE SET
      -- $2 burst, $3 tokens per second; the database's clock for every replica.
      allowed = least($2, b.tokens + extract(epoch FROM now() - b.updated_at)::float8 * $3::float8) >= 1,
      tokens = least($2, b.tokens + extract(epoch FROM now() - b.updated_at)::float8 * $3::float8)
        - CASE WHEN least($2, b.tokens + extract(epoch FROM now() - b.updated_at)::float8 * $3::float8) >= 1 THEN 1 ELSE 0 END,
      updated_at = now()
    RETURNING allowed, tokens";

/// Buckets idle longer than a full refill are as good as new: pruned every this many checks.
const PRUNE_EVERY: u64 = 256;

impl RateLimiter {
    /// `per_minute` tokens a minute (0 = unlimited) with `burst` capacity.
    pub fn new(per_minute: u32, burst: u32) -> Self {
        Self {
            per_second: f64::from(per_minute) / 60.0,
            burst: f64::from(burst.max(1)),
            buckets: Mutex::new(HashMap::new()),
            db: None,
            checks: AtomicU64::new(0),
        }
    }

    /// The same limits, counted in the shared database of `pool` (migrated by the job store).
    pub fn shared(per_minute: u32, burst: u32, pool: Pool) -> Self {
        Self {
            db: Some(pool),
            ..Self::new(per_minute, burst)
        }
    }

    /// Takes a token for `client`, or says how many seconds until one is available.
    pub async fn check(&self, client: &str) -> Result<(), u64> {
        if self.per_second <= 0.0 {
            return Ok(());
        }
        if let Some(pool) = &self.db {
            match self.take_shared(pool, client).await {
                Ok(r) => return r,
                Err(e) => {
                    tracing::warn!(error = %e, "shared rate limit unavailable; counting on this replica")
                }
            }
        }
        self.take_local(client)
    }

    async fn take_shared(&self, pool: &Pool, client: &str) -> Result<Result<(), u64>, String> {
        let c = pool.get().await.map_err(|e| e.to_string())?;
        let st = c.prepare_cached(TAKE).await.map_err(|e| e.to_string())?;
        let row = c
            .query_one(&st, &[&client, &self.burst, &self.per_second])
            .await
            .map_err(|e| e.to_string())?;
        if self.checks.fetch_add(1, Ordering::Relaxed) % PRUNE_EVERY == PRUNE_EVERY - 1 {
            let full_s = self.burst / self.per_second;
            let _ = c
                .execute(
                    "DELETE FROM rate_buckets WHERE updated_at < now() - make_interval(secs => $1)",
                    &[&full_s],
                )
                .await;
        }
        let (allowed, tokens): (bool, f64) = (row.get(0), row.get(1));
        Ok(if allowed {
            Ok(())
        } else {
            Err(self.retry_after(tokens))
        })
    }

    fn retry_after(&self, tokens: f64) -> u64 {
        ((1.0 - tokens) / self.per_second).ceil().max(1.0) as u64
    }

    fn take_local(&self, client: &str) -> Result<(), u64> {
        let now = Instant::now();
        let mut b = self.buckets.lock().expect("rate limiter lock");
        if b.len() > 10_000 {
            let idle = Duration::from_secs_f64(self.burst / self.per_second);
            b.retain(|_, (_, t)| now.duration_since(*t) < idle);
        }
        let (tokens, last) = b.entry(client.to_string()).or_insert((self.burst, now));
        *tokens =
            (*tokens + now.duration_since(*last).as_secs_f64() * self.per_second).min(self.burst);
        *last = now;
        if *tokens >= 1.0 {
            *tokens -= 1.0;
            Ok(())
        } else {
            let left = *tokens;
            drop(b);
            Err(self.retry_after(left))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_client_gets_its_burst_then_waits_and_other_clients_are_unaffected() {
        let r = RateLimiter::new(60, 3);
        let (a, b) = ("10.0.0.1", "key farm-b");
        for _ in 0..3 {
            assert!(r.check(a).await.is_ok());
        }
        assert_eq!(r.check(a).await, Err(1));
        assert!(r.check(b).await.is_ok());
        assert!(
            RateLimiter::new(0, 1).check(a).await.is_ok(),
            "0 means unlimited"
        );
    }
}
