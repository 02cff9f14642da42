//! The paper's benchmark functions F1–F9 (Table 5, CEC-2005 selection), as [`Objective`]s.
//!
//! The extracted Table 5 lost minus signs; the definitions below are the standard ones it names.
//! - READING: F1 is printed `Σ (x_i + 0.5)²` (CEC's step function has a floor inside); we use it as printed.
//! - Known optima: F1–F4, F7 = 0; F5 ≈ 0.998004 (Shekel's foxholes); F6 ≈ 3.0749e−4 (Kowalik);
//!   F8 ≈ −3.86278 (Hartman 3); F9 = −418.9829·n (Schwefel 2.26).

use crate::{Bounds, Objective};
use std::f64::consts::{E, PI};

/// One of F1–F9.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum FunctionId {
    /// Shifted sphere Σ (x + 0.5)², n = 10, [−100, 100].
    F1,
    /// Rastrigin, n = 10, [−5.12, 5.12].
    F2,
    /// Ackley, n = 10, [−32, 32].
    F3,
    /// Rosenbrock, n = 10, [−30, 30].
    F4,
    /// Shekel's foxholes, n = 2, [−65.536, 65.536].
    F5,
    /// Kowalik, n = 4, [−5, 5].
    F6,
    /// Griewank, n = 10, [−600, 600].
    F7,
    /// Hartman 3, n = 3, [0, 1].
    F8,
    /// Schwefel 2.26, n = 30, [−500, 500].
    F9,
}

/// A benchmark function with its Table 5 dimension and bounds.
pub struct Function {
    id: FunctionId,
    bounds: Bounds,
}

const KOWALIK_A: [f64; 11] = [
    0.1957, 0.1947, 0.1735, 0.1600, 0.0844, 0.0627, 0.0456, 0.0342, 0.0323, 0.0235, 0.0246,
];
const KOWALIK_INV_B: [f64; 11] = [0.25, 0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0];
const HARTMAN_C: [f64; 4] = [1.0, 1.2, 3.0, 3.2];
const HARTMAN_A: [[f64; 3]; 4] = [
    [3.0, 10.0, 30.0],
    [0.1, 10.0, 35.0],
    [3.0, 10.0, 30.0],
    [0.1, 10.0, 35.0],
];
const HARTMAN_P: [[f64; 3]; 4] = [
    [0.3689, 0.1170, 0.2673],
    [0.4699, 0.4387, 0.7470],
    [0.1091, 0.8732, 0.5547],
    [0.038150, 0.5743, 0.8828],
];
const FOXHOLE: [f64; 5] = [-32.0, -16.0, 0.0, 16.0, 32.0];

impl FunctionId {
    /// All nine, in order.
    pub const ALL: [FunctionId; 9] = [
        Self::F1,
        Self::F2,
        Self::F3,
        Self::F4,
        Self::F5,
        Self::F6,
        Self::F7,
        Self::F8,
        Self::F9,
    ];

    /// Table 5 dimension and bounds.
    pub fn spec(self) -> (usize, f64, f64) {
        match self {
            Self::F1 => (10, -100.0, 100.0),
            Self::F2 => (10, -5.12, 5.12),
            Self::F3 => (10, -32.0, 32.0),
            Self::F4 => (10, -30.0, 30.0),
            Self::F5 => (2, -65.536, 65.536),
            Self::F6 => (4, -5.0, 5.0),
            Self::F7 => (10, -600.0, 600.0),
            Self::F8 => (3, 0.0, 1.0),
            Self::F9 => (30, -500.0, 500.0),
        }
    }

    /// The known global minimum.
    pub fn optimum(self) -> f64 {
        match self {
            Self::F5 => 0.998_003_837_794_449,
            Self::F6 => 3.074_859_878_056e-4,
            Self::F8 => -3.862_782_147_820_755,
            Self::F9 => -418.982_887_272_433_8 * 30.0,
            _ => 0.0,
        }
    }

    /// Name as printed ("F1" … "F9").
    pub fn name(self) -> &'static str {
        ["F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9"][self as usize]
    }

    /// The function on its Table 5 domain.
    pub fn function(self) -> Function {
        let (n, lo, hi) = self.spec();
        Function {
            id: self,
            bounds: Bounds::uniform(n, lo, hi),
        }
    }
}

impl Function {
    /// Which function.
    pub fn id(&self) -> FunctionId {
        self.id
    }
}

impl Objective for Function {
    fn dim(&self) -> usize {
        self.bounds.dim()
    }
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }
    fn cost(&self, x: &[f64]) -> f64 {
        let n = x.len() as f64;
        match self.id {
            FunctionId::F1 => x.iter().map(|v| (v + 0.5).powi(2)).sum(),
            FunctionId::F2 => x
                .iter()
                .map(|v| v * v - 10.0 * (2.0 * PI * v).cos() + 10.0)
                .sum(),
            FunctionId::F3 => {
                let s2 = x.iter().map(|v| v * v).sum::<f64>() / n;
                let sc = x.iter().map(|v| (2.0 * PI * v).cos()).sum::<f64>() / n;
                -20.0 * (-0.2 * s2.sqrt()).exp() - sc.exp() + 20.0 + E
            }
            FunctionId::F4 => x
                .windows(2)
                .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (w[0] - 1.0).powi(2))
                .sum(),
            FunctionId::F5 => {
                let mut s = 1.0 / 500.0;
                for j in 0..25 {
                    let (a1, a2) = (FOXHOLE[j % 5], FOXHOLE[j / 5]);
                    s += 1.0 / ((j + 1) as f64 + (x[0] - a1).powi(6) + (x[1] - a2).powi(6));
                }
                1.0 / s
            }
            FunctionId::F6 => (0..11)
                .map(|i| {
                    let b = 1.0 / KOWALIK_INV_B[i];
                    KOWALIK_A[i] - x[0] * (b * b + b * x[1]) / (b * b + b * x[2] + x[3])
                })
                .map(|r| r * r)
                .sum(),
            FunctionId::F7 => {
                let s = x.iter().map(|v| v * v).sum::<f64>() / 4000.0;
                let p: f64 = x
                    .iter()
                    .enumerate()
                    .map(|(i, v)| (v / ((i + 1) as f64).sqrt()).cos())
                    .product();
                s - p + 1.0
            }
            FunctionId::F8 => -(0..4)
                .map(|i| {
                    HARTMAN_C[i]
                        * (-(0..3)
                            .map(|j| HARTMAN_A[i][j] * (x[j] - HARTMAN_P[i][j]).powi(2))
                            .sum::<f64>())
                        .exp()
                })
                .sum::<f64>(),
            FunctionId::F9 => x.iter().map(|v| -v * v.abs().sqrt().sin()).sum(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(id: FunctionId, x: &[f64]) -> f64 {
        id.function().cost(x)
    }

    #[test]
    fn each_function_attains_its_known_optimum_at_its_known_minimiser() {
        assert_eq!(at(FunctionId::F1, &[-0.5; 10]), 0.0);
        assert_eq!(at(FunctionId::F2, &[0.0; 10]), 0.0);
        assert!(at(FunctionId::F3, &[0.0; 10]).abs() < 1e-14);
        assert_eq!(at(FunctionId::F4, &[1.0; 10]), 0.0);
        assert!((at(FunctionId::F5, &[-31.97833, -31.97833]) - 0.998004).abs() < 1e-6);
        assert!(
            (at(FunctionId::F6, &[0.192833, 0.190836, 0.123117, 0.135766]) - 3.0749e-4).abs()
                < 1e-8
        );
        assert_eq!(at(FunctionId::F7, &[0.0; 10]), 0.0);
        assert!((at(FunctionId::F8, &[0.114614, 0.555649, 0.852547]) + 3.86278).abs() < 1e-5);
        assert!((at(FunctionId::F9, &[420.968746; 30]) + 418.9829 * 30.0).abs() < 1e-3);
    }

    #[test]
    fn optima_listed_match_the_function_values() {
        assert!(
            (FunctionId::F9.optimum() - at(FunctionId::F9, &[420.968_746_359_982; 30])).abs()
                < 1e-6
        );
        for id in FunctionId::ALL {
            let (n, lo, hi) = id.spec();
            let f = id.function();
            assert_eq!((f.dim(), f.bounds().lo[0], f.bounds().hi[0]), (n, lo, hi));
        }
    }
}
