//! The factorization cache shared by the full and the reduced fast paths: the effective
//! matrix M*0 = M0 + γΔt (C0 + Ω_c G) + βΔt² K0 (or its reduced counterpart) with its
//! Woodbury precomputations, one entry per (Δt, Ω_c), the two most recent kept (a master
//! alternating two step sizes, or a speed ramp crossing a band edge, reuses them).

/// Factorizations of type `F` keyed by (Δt \[s\], Ω_c [rad/s]).
#[derive(Debug, Clone)]
pub(super) struct FactorCache<F> {
    entries: Vec<Entry<F>>,
    built: u64,
}

#[derive(Debug, Clone)]
struct Entry<F> {
    dt: f64,
    omega: f64,
    factors: F,
}

/// Entries kept.
const KEPT: usize = 2;

impl<F> FactorCache<F> {
    pub(super) fn new() -> Self {
        FactorCache {
            entries: Vec::new(),
            built: 0,
        }
    }

    /// Index of the entry for (dt, ω), if there is one.
    pub(super) fn find(&self, dt: f64, omega: f64) -> Option<usize> {
        self.entries
            .iter()
            .position(|e| e.dt == dt && e.omega == omega)
    }

    /// Adds the factors for (dt, ω) (the oldest entry makes room); their index.
    pub(super) fn insert(&mut self, dt: f64, omega: f64, factors: F) -> usize {
        self.built += 1;
        if self.entries.len() == KEPT {
            self.entries.remove(0);
        }
        self.entries.push(Entry { dt, omega, factors });
        self.entries.len() - 1
    }

    /// The factors of entry `i`.
    pub(super) fn get(&self, i: usize) -> &F {
        &self.entries[i].factors
    }

    /// Speed Ω_c of entry `i` [rad/s].
    pub(super) fn omega(&self, i: usize) -> f64 {
        self.entries[i].omega
    }

    /// Factorizations built so far.
    pub(super) fn built(&self) -> u64 {
        self.built
    }
}
