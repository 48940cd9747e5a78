//! The factorization cache shared by the full and the reduced fast paths: the effective
//! matrix M*0 = M0 + γΔt (C0 + Ω_c G) + βΔt² K0 (or its reduced counterpart) with its
//! Woodbury precomputations, one entry per (Δt, Ω_c), the three most recently used kept (a
//! master alternating two step sizes, a speed ramp crossing a band edge, or a step split at
//! a flank crossing into two parts of their own sizes, returns to its entry).

/// Factorizations of type `F` keyed by (Δt \[s\], Ω_c [rad/s]).
#[derive(Debug, Clone)]
pub(super) struct FactorCache<F> {
    entries: Vec<Entry<F>>,
    built: u64,
    /// Counts the uses; each entry keeps the count of its last use.
    clock: u64,
}

#[derive(Debug, Clone)]
struct Entry<F> {
    dt: f64,
    omega: f64,
    used: u64,
    factors: F,
}

/// Entries kept.
const KEPT: usize = 3;

impl<F> FactorCache<F> {
    pub(super) fn new() -> Self {
        FactorCache {
            entries: Vec::new(),
            built: 0,
            clock: 0,
        }
    }

    /// Index of the entry for (dt, ω), if there is one (a use of it).
    fn find(&mut self, dt: f64, omega: f64) -> Option<usize> {
        let i = self
            .entries
            .iter()
            .position(|e| e.dt == dt && e.omega == omega)?;
        self.clock += 1;
        self.entries[i].used = self.clock;
        Some(i)
    }

    /// Adds the factors for (dt, ω) (the least recently used entry makes room); their
    /// index.
    fn insert(&mut self, dt: f64, omega: f64, factors: F) -> usize {
        self.built += 1;
        self.clock += 1;
        let entry = Entry {
            dt,
            omega,
            used: self.clock,
            factors,
        };
        if self.entries.len() < KEPT {
            self.entries.push(entry);
            return self.entries.len() - 1;
        }
        let (i, _) = self
            .entries
            .iter()
            .enumerate()
            .min_by_key(|(_, e)| e.used)
            .expect("KEPT > 0");
        self.entries[i] = entry;
        i
    }

    /// Index of the entry for (dt, ω), built by `factorize` and added if there is none
    /// (the fast paths' one way to their factorization).
    pub(super) fn index<E>(
        &mut self,
        dt: f64,
        omega: f64,
        factorize: impl FnOnce() -> Result<F, E>,
    ) -> Result<usize, E> {
        if let Some(i) = self.find(dt, omega) {
            return Ok(i);
        }
        let factors = factorize()?;
        Ok(self.insert(dt, omega, factors))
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
