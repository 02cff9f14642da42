//! Intervals along a line: union, difference, total length.

/// An interval `[lo, hi]` along a line.
pub type Span = (f64, f64);

/// Sorted disjoint union of spans.
pub fn union(mut s: Vec<Span>) -> Vec<Span> {
    s.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<Span> = Vec::with_capacity(s.len());
    for (lo, hi) in s {
        match out.last_mut() {
            Some(last) if lo <= last.1 => last.1 = last.1.max(hi),
            _ => out.push((lo, hi)),
        }
    }
    out
}

/// `a` minus the union of `cut` (both lists of spans; `a` sorted and disjoint).
pub fn subtract(a: &[Span], cut: &[Span]) -> Vec<Span> {
    let cut = union(cut.to_vec());
    let mut out = Vec::new();
    for &(lo, hi) in a {
        let mut x = lo;
        for &(c0, c1) in &cut {
            if c1 <= x || c0 >= hi {
                continue;
            }
            if c0 > x {
                out.push((x, c0));
            }
            x = x.max(c1);
        }
        if x < hi {
            out.push((x, hi));
        }
    }
    out
}

/// Length of `a ∩ b` (both sorted and disjoint).
pub fn meet(a: &[Span], b: &[Span]) -> f64 {
    let (mut i, mut j, mut s) = (0, 0, 0.0);
    while i < a.len() && j < b.len() {
        let (lo, hi) = (a[i].0.max(b[j].0), a[i].1.min(b[j].1));
        if hi > lo {
            s += hi - lo;
        }
        if a[i].1 < b[j].1 {
            i += 1;
        } else {
            j += 1;
        }
    }
    s
}

/// Total length of sorted disjoint spans.
pub fn total(s: &[Span]) -> f64 {
    s.iter().map(|(a, b)| b - a).sum()
}
