//! A periodic piecewise-linear function of the mesh phase on [0, 2π), allowed to jump at
//! its breakpoints: the representation of every stiffness model (exact mean, min and max;
//! O(log n) evaluation without allocation).

use std::f64::consts::TAU as TWO_PI;

/// Piecewise-linear periodic function on [0, 2π) that may jump at breakpoints.
/// Interval i is [x[i], x[i+1]) with values `start[i]` (right limit at x[i]) and
/// `end[i]` (left limit at x[i+1]).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Periodic {
    pub x: Vec<f64>,
    pub start: Vec<f64>,
    pub end: Vec<f64>,
}

impl Periodic {
    pub(super) fn constant(v: f64) -> Periodic {
        Periodic {
            x: vec![0.0, TWO_PI],
            start: vec![v],
            end: vec![v],
        }
    }

    /// Build from breakpoints (sorted, first 0, last 2π) and a function that is
    /// linear inside each interval (values at the ends are obtained by exact
    /// linear extrapolation from two interior points, which handles jumps).
    pub(super) fn from_linear_pieces(x: Vec<f64>, f: impl Fn(f64) -> f64) -> Periodic {
        let n = x.len() - 1;
        let mut start = Vec::with_capacity(n);
        let mut end = Vec::with_capacity(n);
        for i in 0..n {
            let h = x[i + 1] - x[i];
            let f1 = f(x[i] + 0.25 * h);
            let f3 = f(x[i] + 0.75 * h);
            start.push(1.5 * f1 - 0.5 * f3);
            end.push(1.5 * f3 - 0.5 * f1);
        }
        Periodic { x, start, end }
    }

    /// Periodic linear interpolation through nodes (continuous).
    pub(super) fn from_nodes(nodes: &[(f64, f64)]) -> Periodic {
        let n = nodes.len();
        let (a_last, k_last) = nodes[n - 1];
        let (a0, k0) = nodes[0];
        // value at 0 / 2π by wrap interpolation between last node (shifted by −2π) and first
        let gap = a0 + TWO_PI - a_last;
        let k_at_0 = k_last + (k0 - k_last) * (TWO_PI - a_last) / gap;
        let mut pts: Vec<(f64, f64)> = Vec::with_capacity(n + 2);
        if a0 > 0.0 {
            pts.push((0.0, k_at_0));
        }
        pts.extend_from_slice(nodes);
        pts.push((TWO_PI, if a0 > 0.0 { k_at_0 } else { k0 }));
        let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let start: Vec<f64> = pts[..pts.len() - 1].iter().map(|p| p.1).collect();
        let end: Vec<f64> = pts[1..].iter().map(|p| p.1).collect();
        Periodic { x, start, end }
    }

    #[inline]
    pub(super) fn eval(&self, p: f64) -> f64 {
        let q = p.rem_euclid(TWO_PI);
        let n = self.start.len();
        // index of the interval containing q: last i with x[i] <= q
        let i = (self.x.partition_point(|&xi| xi <= q).max(1) - 1).min(n - 1);
        let h = self.x[i + 1] - self.x[i];
        let t = (q - self.x[i]) / h;
        self.start[i] + (self.end[i] - self.start[i]) * t
    }

    /// Exact mean over one period (trapezoid rule is exact for linear pieces).
    pub(super) fn mean(&self) -> f64 {
        let mut s = 0.0;
        for i in 0..self.start.len() {
            s += 0.5 * (self.start[i] + self.end[i]) * (self.x[i + 1] - self.x[i]);
        }
        s / TWO_PI
    }

    pub(super) fn min(&self) -> f64 {
        self.start
            .iter()
            .chain(&self.end)
            .copied()
            .fold(f64::INFINITY, f64::min)
    }

    pub(super) fn max(&self) -> f64 {
        self.start
            .iter()
            .chain(&self.end)
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    pub(super) fn scaled(&self, k: f64) -> Periodic {
        Periodic {
            x: self.x.clone(),
            start: self.start.iter().map(|v| v * k).collect(),
            end: self.end.iter().map(|v| v * k).collect(),
        }
    }
}
