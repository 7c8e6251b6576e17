//! Decimation for plots: a stream of rows kept within a budget so that
//! what a plot shows survives.
//!
//! The rows are cut into buckets of consecutive rows; of each bucket only
//! the rows where some column (time included) takes its smallest or
//! largest value are kept, in their order. So every spike stays (each
//! bucket's extremes are real rows, at their times), and each bucket's
//! first and last rows stay (time's extremes), which keeps the x range and
//! the line's ends. Buckets start one row wide: until the budget is
//! reached every row is kept, so a run that fits is drawn from all its
//! rows. When the kept rows exceed the budget, the bucket width doubles
//! and neighbouring buckets merge; the extremes of two buckets are the
//! extremes of their extremes, so merging is exact, and the rows need not
//! be counted in advance (an interrupted run is decimated like one that
//! finished).
//!
//! A non-finite value (a gap in a plot) counts as an extreme of its
//! column: the first one of a bucket is kept, so gaps stay visible.

/// Rows (of equal length) kept within a budget.
pub struct Decimator {
    /// Values per row.
    width: usize,
    /// The most rows kept.
    budget: usize,
    /// Input rows per closed bucket.
    rows_per_bucket: u64,
    /// The kept rows, flat…
    kept: Vec<f64>,
    /// …and where each bucket's begin among them (in rows).
    buckets: Vec<usize>,
    /// Input rows in the open (last) bucket.
    open: u64,
}

impl Decimator {
    /// Keeps rows of `width` values, at most `budget` of them (raised to
    /// what two buckets may hold, eight rows per value).
    pub fn new(width: usize, budget: usize) -> Self {
        Self {
            width,
            budget: budget.max(8 * width),
            rows_per_bucket: 1,
            kept: Vec::new(),
            buckets: Vec::new(),
            open: 0,
        }
    }

    /// Adds a row.
    pub fn push(&mut self, row: &[f64]) {
        debug_assert_eq!(row.len(), self.width);
        if self.buckets.is_empty() {
            self.buckets.push(0);
        } else if self.open == self.rows_per_bucket {
            self.reduce_open(2);
            self.buckets.push(self.len());
            self.open = 0;
        }
        self.kept.extend_from_slice(row);
        self.open += 1;
        // The open bucket's extremes are those of its extremes so far.
        self.reduce_open(4);
        if self.len() > self.budget {
            self.coarsen();
        }
    }

    /// Reduces the open bucket to its extremes if it holds more than
    /// `factor` rows per value (reducing seldom keeps a row's cost linear
    /// in its length).
    fn reduce_open(&mut self, factor: usize) {
        let (w, begin) = (self.width, self.buckets[self.buckets.len() - 1]);
        if self.len() - begin > factor * w {
            let reduced = extremes(&self.kept[begin * w..], w);
            self.kept.truncate(begin * w);
            self.kept.extend(reduced);
        }
    }

    /// Rows kept.
    pub fn len(&self) -> usize {
        self.kept.len().checked_div(self.width).unwrap_or(0)
    }

    pub fn is_empty(&self) -> bool {
        self.kept.is_empty()
    }

    /// The kept rows, in order.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.kept.chunks_exact(self.width.max(1))
    }

    /// Doubles the bucket width, merging neighbouring buckets, until the
    /// rows kept fit the budget.
    fn coarsen(&mut self) {
        let w = self.width;
        while self.len() > self.budget && self.buckets.len() > 1 {
            let n = self.buckets.len();
            // The open bucket is merged into the closed one before it when
            // the count is even; alone it stays as it is.
            if n.is_multiple_of(2) {
                self.open += self.rows_per_bucket;
            }
            let mut kept = Vec::with_capacity(self.kept.len());
            let mut buckets = Vec::with_capacity(n.div_ceil(2));
            for pair in (0..n).step_by(2) {
                let begin = self.buckets[pair] * w;
                let end = self.buckets.get(pair + 2).map_or(self.kept.len(), |b| b * w);
                buckets.push(kept.len() / w);
                kept.extend(extremes(&self.kept[begin..end], w));
            }
            self.kept = kept;
            self.buckets = buckets;
            self.rows_per_bucket *= 2;
        }
    }
}

/// Of `rows` (flat, `w` values each), those holding a column's smallest
/// or largest value or its first non-finite one, in order.
fn extremes(rows: &[f64], w: usize) -> Vec<f64> {
    let rows: Vec<&[f64]> = rows.chunks_exact(w).collect();
    let mut keep = vec![false; rows.len()];
    for c in 0..w {
        let (mut lo, mut hi, mut gap) = (None::<usize>, None::<usize>, None::<usize>);
        for (i, r) in rows.iter().enumerate() {
            let v = r[c];
            if !v.is_finite() {
                gap.get_or_insert(i);
                continue;
            }
            if lo.is_none_or(|j| v < rows[j][c]) {
                lo = Some(i);
            }
            if hi.is_none_or(|j| v > rows[j][c]) {
                hi = Some(i);
            }
        }
        for i in [lo, hi, gap].into_iter().flatten() {
            keep[i] = true;
        }
    }
    rows.iter().zip(&keep).filter(|(_, k)| **k).flat_map(|(r, _)| r.iter().copied()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Row `i` of a test stream: time, a slow sine with a one-row spike
    /// at `spike`, and a ramp with a gap (NaN) at `gap`.
    fn row(i: usize, spike: usize, gap: usize) -> [f64; 3] {
        let t = i as f64 * 1e-3;
        let y = (t / 7.0).sin() + if i == spike { 100.0 } else { 0.0 };
        let z = if i == gap { f64::NAN } else { -t };
        [t, y, z]
    }

    #[test]
    fn a_stream_within_the_budget_is_kept_whole() {
        let mut d = Decimator::new(3, 1000);
        let rows: Vec<[f64; 3]> = (0..1000).map(|i| row(i, 10, 20)).collect();
        for r in &rows {
            d.push(r);
        }
        let kept: Vec<&[f64]> = d.rows().collect();
        assert_eq!(kept.len(), 1000);
        for (k, r) in kept.iter().zip(&rows) {
            assert_eq!(k[..2], r[..2]);
        }
    }

    #[test]
    fn a_long_stream_keeps_at_most_the_budget_with_every_extreme() {
        let (n, budget, spike, gap) = (1_000_003, 500, 777_777, 123_456);
        let mut d = Decimator::new(3, budget);
        for i in 0..n {
            d.push(&row(i, spike, gap));
            assert!(d.len() <= budget, "{} rows kept after {i}", d.len());
        }
        let kept: Vec<&[f64]> = d.rows().collect();
        assert!(kept.len() > budget / 4, "only {} rows kept", kept.len());
        // In time order, from the first row to the last.
        assert!(kept.windows(2).all(|w| w[0][0] < w[1][0]));
        assert_eq!(kept[0], row(0, spike, gap));
        assert_eq!(*kept.last().unwrap(), row(n - 1, spike, gap));
        // The spike, the sine's extremes and the gap are there.
        assert!(kept.iter().any(|r| r[1] > 50.0), "the spike is lost");
        let (lo, hi) =
            kept.iter().fold((f64::MAX, f64::MIN), |(l, h), r| (l.min(r[1]), h.max(r[1])));
        let (all_lo, _) = (0..n)
            .map(|i| row(i, spike, gap)[1])
            .fold((f64::MAX, f64::MIN), |(l, h), y| (l.min(y), h.max(y)));
        assert_eq!(lo, all_lo);
        assert_eq!(hi, row(spike, spike, gap)[1]);
        assert!(kept.iter().any(|r| r[2].is_nan()), "the gap is lost");
    }

    #[test]
    fn the_spike_and_the_ends_stay_whatever_the_budget() {
        // Budgets that force the bucket width up at different points.
        for budget in [24, 25, 31, 64, 100] {
            let mut d = Decimator::new(3, budget);
            let n = 10_000;
            for i in 0..n {
                d.push(&row(i, 5_000, n));
            }
            let kept: Vec<&[f64]> = d.rows().collect();
            assert!(kept.len() <= budget.max(24));
            assert!(kept.iter().any(|r| r[1] > 50.0), "budget {budget}: the spike is lost");
            assert_eq!(kept[0][0], 0.0);
            assert_eq!(kept.last().unwrap()[0], (n - 1) as f64 * 1e-3);
        }
    }
}
