//! The table of contents: every algorithm by name, its parameters, and how to build it.
//! Adding an algorithm touches three places: its file, an arm of [`Algorithm`], and [`Algorithm::ALL`].

use super::algorithms::{acgwo, coa, dbo, hhwoa, woa};
use super::params::{ParamError, ParamInfo, ParamSet};
use super::Optimizer;
use serde_json::{Map, Value};

/// Every algorithm the planner can run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Algorithm {
    /// Hybrid multi-strategy DBO (the paper's method): LHS + golden sine + adaptive weights.
    Hmsdbo,
    /// Dung beetle optimizer (Xue & Shen 2022).
    Dbo,
    /// Ablation: HMSDBO without LHS.
    Agdbo,
    /// Ablation: HMSDBO without golden sine.
    Aldbo,
    /// Ablation: HMSDBO without adaptive weights.
    Gldbo,
    /// Adaptive chaotic GWO (reconstructed).
    Acgwo,
    /// Whale optimization algorithm.
    Woa,
    /// Crayfish optimization algorithm.
    Coa,
    /// Hyper-heuristic WOA (reconstructed).
    Hhwoa,
}

impl Algorithm {
    /// All algorithms, the paper's method first.
    pub const ALL: [Algorithm; 9] = [
        Self::Hmsdbo,
        Self::Dbo,
        Self::Agdbo,
        Self::Aldbo,
        Self::Gldbo,
        Self::Acgwo,
        Self::Woa,
        Self::Coa,
        Self::Hhwoa,
    ];

    /// The paper's method and its five baselines.
    pub const PAPER_COMPARISON: [Algorithm; 6] = [
        Self::Hmsdbo,
        Self::Acgwo,
        Self::Dbo,
        Self::Woa,
        Self::Coa,
        Self::Hhwoa,
    ];

    /// The ablation study (§5.4).
    pub const ABLATION: [Algorithm; 5] = [
        Self::Hmsdbo,
        Self::Agdbo,
        Self::Aldbo,
        Self::Gldbo,
        Self::Dbo,
    ];

    /// Registry name (lower case).
    pub fn name(self) -> &'static str {
        match self {
            Self::Hmsdbo => "hmsdbo",
            Self::Dbo => "dbo",
            Self::Agdbo => "agdbo",
            Self::Aldbo => "aldbo",
            Self::Gldbo => "gldbo",
            Self::Acgwo => "acgwo",
            Self::Woa => "woa",
            Self::Coa => "coa",
            Self::Hhwoa => "hhwoa",
        }
    }

    /// Parses a registry name.
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|a| a.name() == s)
    }

    /// One line on what it is and where it comes from.
    pub fn summary(self) -> &'static str {
        match self {
            Self::Hmsdbo => "HMSDBO (Fei et al. 2025): DBO + Latin hypercube init + golden sine rollers + hybrid adaptive weights",
            Self::Dbo => "DBO (Xue & Shen 2022), reference-code semantics",
            Self::Agdbo => "AGDBO ablation: HMSDBO without Latin hypercube init",
            Self::Aldbo => "ALDBO ablation: HMSDBO without golden sine (tangent dance kept)",
            Self::Gldbo => "GLDBO ablation: HMSDBO without hybrid adaptive weights",
            Self::Acgwo => "ACGWO (reconstructed): GWO + logistic chaotic init + linear a",
            Self::Woa => "WOA (Mirjalili & Lewis 2016), WOA.m semantics",
            Self::Coa => "COA, crayfish optimization (Jia et al. 2023), COA.m semantics",
            Self::Hhwoa => "HHWOA (reconstructed): roulette hyper-heuristic over WOA and DE moves",
        }
    }

    /// True for algorithms whose definition had to be reconstructed.
    pub fn reconstructed(self) -> bool {
        matches!(self, Self::Acgwo | Self::Hhwoa)
    }

    /// The declared parameters.
    pub fn params(self) -> &'static [ParamInfo] {
        match self {
            Self::Hmsdbo | Self::Dbo | Self::Agdbo | Self::Aldbo | Self::Gldbo => dbo::PARAMS,
            Self::Acgwo => acgwo::PARAMS,
            Self::Woa => woa::PARAMS,
            Self::Coa => coa::PARAMS,
            Self::Hhwoa => hhwoa::PARAMS,
        }
    }

    fn strategies(self) -> dbo::Strategies {
        let s = |lhs, golden_sine, adaptive_weights| dbo::Strategies {
            lhs,
            golden_sine,
            adaptive_weights,
        };
        match self {
            Self::Hmsdbo => s(true, true, true),
            Self::Agdbo => s(false, true, true),
            Self::Aldbo => s(true, false, true),
            Self::Gldbo => s(true, true, false),
            _ => s(false, false, false),
        }
    }
}

/// An algorithm with a validated parameter set.
#[derive(Clone, Debug, PartialEq)]
pub struct AlgorithmSpec {
    /// Which algorithm.
    pub algorithm: Algorithm,
    /// Its parameters.
    pub params: ParamSet,
}

impl AlgorithmSpec {
    /// The algorithm with its default parameters.
    pub fn default_for(algorithm: Algorithm) -> Self {
        Self {
            algorithm,
            params: ParamSet::defaults(algorithm.params()),
        }
    }

    /// The algorithm with `given` overriding the defaults.
    pub fn new(algorithm: Algorithm, given: &Map<String, Value>) -> Result<Self, Vec<ParamError>> {
        Ok(Self {
            algorithm,
            params: ParamSet::resolve(algorithm.params(), given)?,
        })
    }

    /// A fresh optimizer.
    pub fn build(&self) -> Box<dyn Optimizer> {
        let p = &self.params;
        match self.algorithm {
            a @ (Algorithm::Hmsdbo
            | Algorithm::Dbo
            | Algorithm::Agdbo
            | Algorithm::Aldbo
            | Algorithm::Gldbo) => Box::new(dbo::Dbo::new(a.name(), a.strategies(), p)),
            Algorithm::Acgwo => Box::new(acgwo::Acgwo::new(p)),
            Algorithm::Woa => Box::new(woa::Woa::new(p)),
            Algorithm::Coa => Box::new(coa::Coa::new(p)),
            Algorithm::Hhwoa => Box::new(hhwoa::Hhwoa::new(p)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_algorithm_round_trips_through_its_name_and_builds_an_optimizer_of_that_name() {
        for a in Algorithm::ALL {
            assert_eq!(Algorithm::parse(a.name()), Some(a));
            assert_eq!(AlgorithmSpec::default_for(a).build().name(), a.name());
            let json = serde_json::to_string(&a).unwrap();
            assert_eq!(json, format!("\"{}\"", a.name()));
        }
    }

    #[test]
    fn the_dbo_family_differs_only_in_its_three_strategy_flags() {
        let flags: Vec<_> = Algorithm::ABLATION.iter().map(|a| a.strategies()).collect();
        let distinct: std::collections::HashSet<_> = flags
            .iter()
            .map(|s| (s.lhs, s.golden_sine, s.adaptive_weights))
            .collect();
        assert_eq!(distinct.len(), 5);
        assert_eq!(
            Algorithm::Dbo.strategies(),
            dbo::Strategies {
                lhs: false,
                golden_sine: false,
                adaptive_weights: false
            }
        );
    }
}
