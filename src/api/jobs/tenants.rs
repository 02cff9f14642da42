//! `max_running_per_tenant`: how many jobs of one tenant this replica runs at once. Claims on a
//! replica take turns, so that two idle workers cannot both take a tenant's last slot; a tenant at
//! its cap is passed over in the queue (its jobs keep their place) until one of its jobs ends.
//! The cap is per replica: with `R` replicas one tenant runs at most `R × cap` jobs.

use std::collections::HashMap;
use std::sync::Mutex;

/// The jobs of each tenant running on this replica, and the cap.
pub struct TenantSlots {
    /// Most jobs of one tenant at once (0 = no cap).
    cap: usize,
    running: Mutex<HashMap<String, usize>>,
    turn: tokio::sync::Mutex<()>,
}

/// The tenant name of a job (`""`: no tenant, with `auth = "none"`).
fn name(owner: Option<&str>) -> String {
    owner.unwrap_or_default().to_string()
}

impl TenantSlots {
    /// Slots with at most `cap` running jobs per tenant (0 = no cap).
    pub fn new(cap: usize) -> Self {
        Self {
            cap,
            running: Mutex::default(),
            turn: tokio::sync::Mutex::new(()),
        }
    }

    /// Waits for this replica's turn to claim (held until the claimed job is [`Self::started`]).
    pub async fn turn(&self) -> tokio::sync::MutexGuard<'_, ()> {
        self.turn.lock().await
    }

    fn running(&self) -> std::sync::MutexGuard<'_, HashMap<String, usize>> {
        self.running.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The tenants at their cap, whose queued jobs the next claim passes over.
    pub fn full(&self) -> Vec<String> {
        if self.cap == 0 {
            return Vec::new();
        }
        let running = self.running();
        let mut v: Vec<String> = (running.iter())
            .filter(|(_, &n)| n >= self.cap)
            .map(|(t, _)| t.clone())
            .collect();
        v.sort();
        v
    }

    /// A job of `owner` started here.
    pub fn started(&self, owner: Option<&str>) {
        *self.running().entry(name(owner)).or_default() += 1;
    }

    /// A job of `owner` ended here; true when that freed a slot a queued job may be waiting for.
    pub fn finished(&self, owner: Option<&str>) -> bool {
        let mut running = self.running();
        let t = name(owner);
        let n = running.get(&t).copied().unwrap_or(0);
        if n <= 1 {
            running.remove(&t);
        } else {
            running.insert(t, n - 1);
        }
        self.cap > 0 && n >= self.cap
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tenant_at_its_cap_is_full_until_one_of_its_jobs_ends() {
        let s = TenantSlots::new(2);
        s.started(Some("a"));
        s.started(Some("b"));
        assert!(s.full().is_empty());
        s.started(Some("a"));
        assert_eq!(s.full(), vec!["a".to_string()]);
        assert!(s.finished(Some("a")), "a slot of a full tenant was freed");
        assert!(s.full().is_empty());
        assert!(!s.finished(Some("b")));
    }

    #[test]
    fn no_cap_never_passes_over_a_tenant() {
        let s = TenantSlots::new(0);
        for _ in 0..5 {
            s.started(None);
        }
        assert!(s.full().is_empty());
        assert!(!s.finished(None));
    }
}
