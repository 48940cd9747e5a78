//! Backlash: the piecewise tooth-force law of a gear mesh with clearance, and where the
//! mesh deflection crosses a flank within a step.
//!
//! With the normal backlash j ≥ 0 (ISO 21771 j_bn, measured along the contact normal n of
//! `mesh.rs`) and the mesh deflection δ = v·q (positive when the drive flanks press):
//! ```text
//! drive flank   δ > 0          F = k(t) δ + c δ̇
//! separated     −j ≤ δ ≤ 0     F = 0            (no stiffness, no mesh damping)
//! back flank    δ < −j         F = k(t) (δ + j) + c δ̇
//! ```
//! (Kahraman & Singh, J. Sound Vib. 142 (1990) 49–75, with the clearance 2b = j shifted
//! so that δ = 0 is the drive flank's contact.) The back flank takes the drive flank's
//! stiffness at the same mesh phase. j = 0 is the linear mesh: both contact laws are
//! F = k δ + c δ̇, and a step never looks for flank changes.
//!
//! In each state the law is affine, F = a [k (δ + o) + c δ̇] with a ∈ {0, 1} and the
//! offset o ∈ {0, j}: within a step the state is one of the three, and a step that
//! crosses a flank is split at the crossing ([`Backlash::first_crossing`]).

use serde::{Deserialize, Serialize};

/// Which flanks are in contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum ContactState {
    /// The drive flanks press (δ > 0, and the only state without backlash).
    #[default]
    Drive,
    /// The teeth are apart (−j ≤ δ ≤ 0).
    Separated,
    /// The back flanks press (δ < −j).
    Back,
}

impl ContactState {
    /// The integer code of the state (the FMU's state format): 0 drive, 1 separated, 2 back.
    pub fn code(self) -> u8 {
        match self {
            ContactState::Drive => 0,
            ContactState::Separated => 1,
            ContactState::Back => 2,
        }
    }

    /// The state of a code ([`Self::code`]).
    pub fn from_code(code: u8) -> Option<ContactState> {
        match code {
            0 => Some(ContactState::Drive),
            1 => Some(ContactState::Separated),
            2 => Some(ContactState::Back),
            _ => None,
        }
    }

    /// The weight of drive-flank contact in `mesh.contact`: +1 drive, 0 separated, −1 back.
    pub fn flank_sign(self) -> f64 {
        match self {
            ContactState::Drive => 1.0,
            ContactState::Separated => 0.0,
            ContactState::Back => -1.0,
        }
    }
}

/// The clearance of a mesh and its force law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Backlash {
    /// Normal backlash j ≥ 0 \[m\].
    pub clearance: f64,
}

impl Backlash {
    /// The state a deflection δ \[m\] lies in (the boundaries belong to the separated band).
    pub fn state_of(&self, delta: f64) -> ContactState {
        if delta > 0.0 {
            ContactState::Drive
        } else if delta < -self.clearance {
            ContactState::Back
        } else {
            ContactState::Separated
        }
    }

    /// The law of `state` as (a, o): F = a [k (δ + o) + c δ̇] (module docs).
    pub fn law(&self, state: ContactState) -> (f64, f64) {
        match state {
            ContactState::Drive => (1.0, 0.0),
            ContactState::Separated => (0.0, 0.0),
            ContactState::Back => (1.0, self.clearance),
        }
    }

    /// The tooth force F \[N\] of `state` at stiffness k [N/m], damping c [N·s/m],
    /// deflection δ \[m\] and its rate δ̇ [m/s].
    pub fn force(&self, state: ContactState, k: f64, c: f64, delta: f64, rate: f64) -> f64 {
        let (a, o) = self.law(state);
        a * (k * (delta + o) + c * rate)
    }

    /// The flanks through which δ can leave `state`'s band: (flank δ \[m\], +1 if the band
    /// lies above it and −1 if below, the state δ enters when it crosses it).
    fn exits(&self, state: ContactState) -> [Option<(f64, f64, ContactState)>; 2] {
        let j = -self.clearance;
        match state {
            ContactState::Drive => [Some((0.0, 1.0, ContactState::Separated)), None],
            ContactState::Separated => [
                Some((0.0, -1.0, ContactState::Drive)),
                Some((j, 1.0, ContactState::Back)),
            ],
            ContactState::Back => [Some((j, -1.0, ContactState::Separated)), None],
        }
    }

    /// Where a step of length h \[s\] taken in `state` leaves it first: the cubic Hermite
    /// interpolant of the step, δ(0) = δ0, δ̇(0) = v0, δ(h) = δ1, δ̇(h) = v1, against the
    /// band's flanks. `None` if it stays in the band; else the time of the first crossing
    /// in (0, h] \[s\] and the state entered. A touch without a sign change is no crossing;
    /// a start a rounding error outside the band counts as inside.
    pub fn first_crossing(
        &self,
        state: ContactState,
        (d0, v0): (f64, f64),
        (d1, v1): (f64, f64),
        h: f64,
    ) -> Option<(f64, ContactState)> {
        let cubic = Hermite::new(d0, v0, d1, v1, h);
        self.exits(state)
            .into_iter()
            .flatten()
            .filter_map(|(level, side, next)| cubic.first_exit(level, side).map(|t| (t, next)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }
}

/// δ(t) = d0 + v0 t + c2 t² + c3 t³ on [0, h], the cubic with the given end values and
/// slopes.
struct Hermite {
    c: [f64; 4],
    h: f64,
}

impl Hermite {
    fn new(d0: f64, v0: f64, d1: f64, v1: f64, h: f64) -> Hermite {
        let dd = (d1 - d0) / h;
        let c2 = (3.0 * dd - 2.0 * v0 - v1) / h;
        let c3 = (v0 + v1 - 2.0 * dd) / (h * h);
        Hermite {
            c: [d0, v0, c2, c3],
            h,
        }
    }

    fn at(&self, t: f64) -> f64 {
        let c = &self.c;
        c[0] + t * (c[1] + t * (c[2] + t * c[3]))
    }

    /// The first t in (0, h] where `side`·(δ − level) turns negative, found exactly: the
    /// cubic is monotone between its stationary points (the roots of its quadratic
    /// derivative), so a sign change within a piece is bracketed by its ends.
    fn first_exit(&self, level: f64, side: f64) -> Option<f64> {
        let g = |t: f64| side * (self.at(t) - level);
        let [_, b, c2, c3] = self.c;
        // δ̇ = b + 2 c2 t + 3 c3 t²: its roots in (0, h) split [0, h] into monotone pieces.
        let mut cuts = [0.0, self.h, self.h, self.h];
        let (qa, qb, qc) = (3.0 * c3, 2.0 * c2, b);
        let mut roots = [f64::NAN; 2];
        if qa != 0.0 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let s = disc.sqrt();
                let q = -0.5 * (qb + qb.signum() * s);
                roots = [q / qa, if q != 0.0 { qc / q } else { f64::NAN }];
            }
        } else if qb != 0.0 {
            roots[0] = -qc / qb;
        }
        roots.sort_by(f64::total_cmp);
        let mut n = 1;
        for r in roots {
            if r > 0.0 && r < self.h {
                cuts[n] = r;
                n += 1;
            }
        }
        cuts[n..].iter_mut().for_each(|c| *c = self.h);
        let mut lo = 0.0;
        for &hi in &cuts[1..=n] {
            // The band is left where g passes below 0; g(lo) ≥ 0 here, but for a start a
            // rounding error outside the band (just after a crossing), which counts as in.
            if g(hi) < 0.0 {
                return Some(bisect(&g, lo, hi));
            }
            lo = hi;
        }
        None
    }
}

/// The root of a monotone g with g(hi) < 0 (and g(lo) ≥ 0 but for rounding), to the last
/// bit: the first t where g < 0.
fn bisect(g: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(mid) >= 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}
