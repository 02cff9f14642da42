//! Per-client token buckets for submits: `rate_limit_per_minute` tokens a minute, `rate_limit_burst`
//! at most; an empty bucket answers 429 with `Retry-After`. Keyed by the API key's tenant when auth is
//! on, else by the client address. Idle buckets are dropped so memory stays bounded.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// A set of token buckets.
pub struct RateLimiter {
    per_second: f64,
    burst: f64,
    buckets: Mutex<HashMap<String, (f64, Instant)>>,
}

impl RateLimiter {
    /// `per_minute` tokens a minute (0 = unlimited) with `burst` capacity.
    pub fn new(per_minute: u32, burst: u32) -> Self {
        Self {
            per_second: f64::from(per_minute) / 60.0,
            burst: f64::from(burst.max(1)),
            buckets: Mutex::new(HashMap::new()),
        }
    }

    /// Takes a token for `client`, or says how many seconds until one is available.
    pub fn check(&self, client: &str) -> Result<(), u64> {
        if self.per_second <= 0.0 {
            return Ok(());
        }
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
            Err(((1.0 - *tokens) / self.per_second).ceil().max(1.0) as u64)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_client_gets_its_burst_then_waits_and_other_clients_are_unaffected() {
        let r = RateLimiter::new(60, 3);
        let (a, b) = ("10.0.0.1", "key farm-b");
        for _ in 0..3 {
            assert!(r.check(a).is_ok());
        }
        assert_eq!(r.check(a), Err(1));
        assert!(r.check(b).is_ok());
        assert!(RateLimiter::new(0, 1).check(a).is_ok(), "0 means unlimited");
    }
}
