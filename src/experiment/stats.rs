//! Summary statistics and the Wilcoxon rank-sum (Mann–Whitney U) test.

/// Arithmetic mean (NaN for an empty sample).
pub fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Sample standard deviation with `n − 1` (MATLAB's `std`); 0 for one value, NaN for none.
pub fn std(v: &[f64]) -> f64 {
    match v.len() {
        0 => f64::NAN,
        1 => 0.0,
        n => {
            let m = mean(v);
            (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
        }
    }
}

/// Median (mean of the two middle values for an even count; NaN for none).
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => s[n / 2],
        n => (s[n / 2 - 1] + s[n / 2]) / 2.0,
    }
}

/// Complementary error function, `erfc(x)`, with fractional error below 1.2e−7 everywhere
/// (Chebyshev fit of Press et al., *Numerical Recipes*, 2nd ed., §6.2, `erfcc`).
pub fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let poly = -z * z - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    let r = t * poly.exp();
    if x >= 0.0 {
        r
    } else {
        2.0 - r
    }
}

/// Two-sided p-value of the Mann–Whitney U (Wilcoxon rank-sum) test of `a` against `b`: average ranks
/// for ties, tie-corrected variance, normal approximation without continuity correction (what
/// `scipy.stats.mannwhitneyu(a, b, method="asymptotic", use_continuity=False)` computes).
/// `+∞` values rank as the largest. Returns 1 when every value is equal (no evidence of a difference)
/// and NaN when a sample is empty.
pub fn rank_sum_p(a: &[f64], b: &[f64]) -> f64 {
    let (n1, n2) = (a.len() as f64, b.len() as f64);
    if a.is_empty() || b.is_empty() {
        return f64::NAN;
    }
    let mut all: Vec<(f64, bool)> = a
        .iter()
        .map(|&x| (x, true))
        .chain(b.iter().map(|&x| (x, false)))
        .collect();
    all.sort_by(|p, q| p.0.total_cmp(&q.0));
    let n = all.len();
    let (mut r1, mut ties) = (0.0, 0.0);
    let mut i = 0;
    while i < n {
        let mut j = i;
        while j + 1 < n && all[j + 1].0 == all[i].0 {
            j += 1;
        }
        let rank = (i + j) as f64 / 2.0 + 1.0; // ranks are 1-based
        let t = (j - i + 1) as f64;
        ties += t * t * t - t;
        r1 += all[i..=j].iter().filter(|e| e.1).count() as f64 * rank;
        i = j + 1;
    }
    let u1 = r1 - n1 * (n1 + 1.0) / 2.0;
    let nn = n1 + n2;
    let var = n1 * n2 / 12.0 * ((nn + 1.0) - ties / (nn * (nn - 1.0)));
    if var <= 0.0 {
        return 1.0;
    }
    let z = (u1 - n1 * n2 / 2.0) / var.sqrt();
    erfc(z.abs() / std::f64::consts::SQRT_2).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference values computed here with SciPy 1.17.1:
    //   scipy.stats.mannwhitneyu(A, B, alternative="two-sided", method="asymptotic", use_continuity=False)
    const A: [f64; 9] = [1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30];
    // 3.14 is a sample value, not an approximation of π.
    #[allow(clippy::approx_constant)]
    const B: [f64; 9] = [0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29];

    #[test]
    fn rank_sum_p_matches_scipy_mannwhitneyu_on_a_small_sample() {
        // SciPy: statistic 58.0, pvalue 0.12189099149676101
        assert!(
            (rank_sum_p(&A, &B) - 0.121_890_991_496_761).abs() < 1e-6,
            "{}",
            rank_sum_p(&A, &B)
        );
        assert!((rank_sum_p(&B, &A) - 0.121_890_991_496_761).abs() < 1e-6);
    }

    #[test]
    fn rank_sum_p_applies_the_tie_correction() {
        // SciPy mannwhitneyu([1,2,2,3,3,3,4], [3,4,4,5,5,6]): statistic 3.5, pvalue 0.010563221110373394
        // (ranksums, which has no tie correction, gives 0.012419330651552265)
        let p = rank_sum_p(
            &[1.0, 2.0, 2.0, 3.0, 3.0, 3.0, 4.0],
            &[3.0, 4.0, 4.0, 5.0, 5.0, 6.0],
        );
        assert!((p - 0.010_563_221_110_373).abs() < 1e-6, "{p}");
    }

    #[test]
    fn identical_samples_give_p_one_and_infinities_rank_last() {
        assert_eq!(rank_sum_p(&[0.0; 5], &[0.0; 5]), 1.0);
        let p = rank_sum_p(&[1.0, 2.0, 3.0], &[f64::INFINITY; 3]);
        assert!(p < 0.1, "{p}");
    }

    #[test]
    fn summary_statistics_match_hand_values() {
        let v = [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0];
        assert_eq!(mean(&v), 5.0);
        assert!((std(&v) - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert_eq!(median(&v), 4.5);
        assert!((erfc(0.5) - 0.479_500_122_186_953).abs() < 1e-7);
    }
}
