//! The figures' record of a run: every plotted series reduced as the run goes
//! to the minimum and the maximum sample of each of a fixed number of time
//! buckets over the run's span (about two per pixel column of a figure), so
//! chattering stays visible as a band, a spike stays a spike, and the memory
//! is the same whatever the run's length.

use std::collections::HashMap;

use crate::analysis::columns_of;
use crate::cosim::{Observer, RunStart};

/// Largest number of points drawn per line (two per bucket).
pub const MAX_POINTS: usize = 4000;

/// Floor of the log-scale figures: |error| below it is drawn at it.
pub const LOG_FLOOR: f64 = 1e-10;

#[derive(Clone, Copy, Debug)]
struct Bucket {
    min: (f64, f64),
    max: (f64, f64),
    used: bool,
}

const EMPTY: Bucket = Bucket {
    min: (0.0, 0.0),
    max: (0.0, 0.0),
    used: false,
};

/// One series' minimum and maximum sample per time bucket, and its first
/// and last sample.
#[derive(Clone, Debug)]
pub struct Decimator {
    t0: f64,
    width: f64,
    buckets: Vec<Bucket>,
    first: Option<(f64, f64)>,
    last: Option<(f64, f64)>,
}

impl Decimator {
    /// `buckets` buckets of equal width over [t0, t1].
    pub fn new(t0: f64, t1: f64, buckets: usize) -> Decimator {
        let n = buckets.max(1);
        Decimator {
            t0,
            width: ((t1 - t0) / n as f64).max(f64::MIN_POSITIVE),
            buckets: vec![EMPTY; n],
            first: None,
            last: None,
        }
    }

    pub fn push(&mut self, t: f64, y: f64) {
        let i = (((t - self.t0) / self.width).max(0.0) as usize).min(self.buckets.len() - 1);
        let b = &mut self.buckets[i];
        if !b.used {
            *b = Bucket {
                min: (t, y),
                max: (t, y),
                used: true,
            };
        } else {
            if y < b.min.1 {
                b.min = (t, y);
            }
            if y > b.max.1 {
                b.max = (t, y);
            }
        }
        self.first.get_or_insert((t, y));
        self.last = Some((t, y));
    }

    /// The kept samples in time order: the first, each bucket's extremes,
    /// the last.
    pub fn points(&self) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = Vec::with_capacity(2 * self.buckets.len() + 2);
        let mut put = |p: (f64, f64)| {
            if out.last().is_none_or(|q| q.0 < p.0) {
                out.push(p);
            }
        };
        self.first.into_iter().for_each(&mut put);
        for b in self.buckets.iter().filter(|b| b.used) {
            let (a, c) = if b.min.0 <= b.max.0 {
                (b.min, b.max)
            } else {
                (b.max, b.min)
            };
            put(a);
            put(c);
        }
        self.last.into_iter().for_each(&mut put);
        out
    }
}

/// How a plotted series is computed from a row.
#[derive(Clone, Debug)]
enum Source {
    Column(usize),
    /// |a - b|, at least [`LOG_FLOOR`].
    AbsDiff(usize, usize),
    /// The Euclidean norm of the columns, at least [`LOG_FLOOR`].
    Norm(Vec<usize>),
}

impl Source {
    fn value(&self, row: &[f64]) -> f64 {
        match self {
            Source::Column(c) => row[*c],
            Source::AbsDiff(a, b) => (row[*a] - row[*b]).abs().max(LOG_FLOOR),
            Source::Norm(cs) => cs
                .iter()
                .map(|&k| row[k] * row[k])
                .sum::<f64>()
                .sqrt()
                .max(LOG_FLOOR),
        }
    }
}

/// The plotted series, as the figures name them: `xi[i]`, `xi_d[i]`,
/// `tau_thr[j]`, `tau_q[j]` as recorded; `error[i]` = |xi_i - xi_d,i|; and
/// `ee_position_error`, `ee_orientation_error`, the norms of the
/// controller's `ee_error[1..3]` and `ee_error[4..6]`.
fn sources(columns: &[String]) -> Vec<(String, Source)> {
    let mut out = Vec::new();
    for name in ["xi", "xi_d", "tau_thr", "tau_q"] {
        for (k, c) in columns.iter().enumerate() {
            if c.strip_prefix(name).is_some_and(|r| r.starts_with('[')) {
                out.push((c.clone(), Source::Column(k)));
            }
        }
    }
    if let (Some(xi), Some(xd)) = (
        columns_of(columns, "xi", 14),
        columns_of(columns, "xi_d", 14),
    ) {
        for i in 0..14 {
            out.push((format!("error[{}]", i + 1), Source::AbsDiff(xi[i], xd[i])));
        }
    }
    if let Some(e) = columns_of(columns, "ee_error", 6) {
        out.push(("ee_position_error".into(), Source::Norm(e[..3].to_vec())));
        out.push(("ee_orientation_error".into(), Source::Norm(e[3..].to_vec())));
    }
    out
}

/// The figures' record of a run: an [`Observer`] of bounded size.
#[derive(Debug, Default)]
pub struct PlotRecord {
    series: Vec<(String, Source, Decimator)>,
    index: HashMap<String, usize>,
    rows: u64,
    t0: f64,
    t_end: f64,
}

impl PlotRecord {
    pub fn new() -> PlotRecord {
        PlotRecord::default()
    }

    /// Rows seen.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Time of the first and of the last row seen.
    pub fn span(&self) -> (f64, f64) {
        (self.t0, self.t_end)
    }

    /// The decimated samples of a series ([`sources`] names them).
    pub fn series(&self, name: &str) -> Result<Vec<(f64, f64)>, String> {
        let i = self.index.get(name).ok_or_else(|| format!("no {name}"))?;
        Ok(self.series[*i].2.points())
    }
}

impl Observer for PlotRecord {
    fn start(&mut self, run: &RunStart<'_>) {
        let d = Decimator::new(run.start, run.stop, MAX_POINTS / 2);
        self.series = sources(run.columns)
            .into_iter()
            .map(|(n, s)| (n, s, d.clone()))
            .collect();
        self.index = self
            .series
            .iter()
            .enumerate()
            .map(|(i, s)| (s.0.clone(), i))
            .collect();
    }

    fn row(&mut self, row: &[f64]) {
        if self.rows == 0 {
            self.t0 = row[0];
        }
        self.rows += 1;
        self.t_end = row[0];
        for (_, s, d) in self.series.iter_mut() {
            d.push(row[0], s.value(row));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Decimator;

    /// Decimation keeps only samples of the series, in time order, and keeps
    /// the extremes of every bucket (so of the whole series), the first and
    /// the last sample; a series shorter than the buckets passes unchanged.
    #[test]
    fn decimation_keeps_extremes_and_only_real_samples() {
        let n = 20_001;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
        // A chattering signal with one spike.
        let mut y: Vec<f64> = (0..n)
            .map(|i| if i % 3 == 0 { 1.0 } else { -1.0 } * (1.0 + (i as f64 * 1e-3).sin()))
            .collect();
        y[12_345] = 40.0;
        let mut dec = Decimator::new(0.0, 20.0, 2000);
        for i in 0..n {
            dec.push(t[i], y[i]);
        }
        let d = dec.points();
        assert!(d.len() <= 4002);
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "time order");
        for &(ti, yi) in &d {
            let i = (ti * 1e3).round() as usize;
            assert_eq!((t[i], y[i]), (ti, yi), "a sample of the series");
        }
        let max = d.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let min = d.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        assert_eq!(max, 40.0);
        assert_eq!(min, y.iter().copied().fold(f64::INFINITY, f64::min));
        assert_eq!(d.first().unwrap().0, 0.0);
        assert_eq!(d.last().unwrap().0, t[n - 1]);
        // Chattering stays a band: both signs in every bucket of 10 samples.
        assert!(d.len() > 3900, "{}", d.len());
        let mut short = Decimator::new(0.0, 20.0, 2000);
        for i in 0..10 {
            short.push(t[i] * 1000.0, y[i]);
        }
        assert_eq!(short.points().len(), 10);
    }
}
