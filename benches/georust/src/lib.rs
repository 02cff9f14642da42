//! Our planar geometry as the study runs it, next to the georust glue ([`glue`]). What the
//! workspace crates make public is used from them (re-exported here). The rest is our own text,
//! word for word: the planner's zone checks and GeoJSON reader as `#[path]` modules
//! ([`scenario`]), and two private functions that no module path can reach, copied by build.rs
//! ([`private`]).
#![allow(dead_code, missing_docs)]

pub use uavplan_core::airspace;
pub use uavplan_core::coverage;
pub use uavplan_core::coverage::polygon::signed_area2;
pub use uavplan_core::crossings;
pub use uavplan_outputs::export::zones;

pub mod glue;
pub mod scenario;

/// Private functions of ours, verbatim (build.rs).
pub mod private {
    pub mod offset {
        use crate::airspace::P2;
        use crate::zones::DISC_VERTICES;
        use std::f64::consts::TAU;
        include!(concat!(env!("OUT_DIR"), "/offset_private.rs"));
        pub fn raw(v: &[P2], b: f64) -> (Vec<P2>, Vec<usize>) {
            raw_offset_from(v, b)
        }
        pub fn split(p: P2, r: P2, q: P2, s: P2, eps: f64, out: &mut Vec<f64>) {
            splits(p, r, q, s, eps, out)
        }
        pub fn minus(a: P2, b: P2) -> P2 {
            sub(a, b)
        }
    }
    pub mod bench_field {
        use crate::coverage::polygon::P2;
        use rand::Rng as _;
        pub type Rng = rand_chacha::ChaCha8Rng;
        include!(concat!(env!("OUT_DIR"), "/coverage_field.rs"));
        /// The ring of coverage-bench field `k`, placed as `spec_of` places it (`MARGIN_M` = 150).
        pub fn bench_field(k: u64) -> Vec<P2> {
            use rand::SeedableRng;
            let mut rng = Rng::seed_from_u64(0xc0_7e_2a_9e ^ k);
            let mut ring = field(&mut rng, k % 2 == 1);
            let lo = ring
                .iter()
                .fold([f64::INFINITY; 2], |l, p| [l[0].min(p[0]), l[1].min(p[1])]);
            ring.iter_mut()
                .for_each(|p| *p = [p[0] - lo[0] + 150.0, p[1] - lo[1] + 150.0]);
            ring
        }
    }
}
