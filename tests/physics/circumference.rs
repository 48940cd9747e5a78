//! Tests of `helical_gear_rotor::strength::circumference`: the continuous maximum of each
//! criterion around a circle of a section.
//!
//! Independent reference: the stress tensor of `section::stress_at` at 3,600 equally spaced
//! angles, its criteria from the general principal-stress solver `criteria::evaluate` (not
//! the plane closed forms the module uses), and every dense local maximum refined by
//! golden-section search (no derivatives) to 1e-13 rad. The module must agree within 1e-9
//! of the criterion's maximum. Closed forms: pure torsion (uniform τ = T·r/J) and pure
//! bending (σ = M·r/I at the fibre of the moment's plane).

use std::f64::consts::TAU;

use helical_gear_rotor::strength::circumference::{AngleMax, CircleStress, CriteriaPieces};
use helical_gear_rotor::strength::criteria::{UstParams, evaluate};
use helical_gear_rotor::strength::section::{Resultants, Section, stress_at};

const DENSE: usize = 3_600;
const TOL: f64 = 1e-9;

/// A small deterministic generator (xorshift64*), uniform in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }
}

fn criteria_at(
    section: &Section,
    r: &Resultants,
    radius: f64,
    phi: f64,
    ust: &UstParams,
) -> [f64; 4] {
    let c = evaluate(&stress_at(section, r, radius, phi), ust);
    [c.von_mises, c.tresca, c.twin_shear, c.unified]
}

/// Golden-section maximum of `f` on [a, b] to a bracket of 1e-13.
fn golden(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (f(x1), f(x2));
    while b - a > 1e-13 {
        if f1 < f2 {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + g * (b - a);
            f2 = f(x2);
        } else {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - g * (b - a);
            f1 = f(x1);
        }
    }
    f1.max(f2).max(f(a)).max(f(b))
}

/// The reference maxima of the four criteria around the circle (module docs).
fn reference(section: &Section, r: &Resultants, radius: f64, ust: &UstParams) -> [f64; 4] {
    let h = TAU / DENSE as f64;
    let dense: Vec<[f64; 4]> = (0..DENSE)
        .map(|k| criteria_at(section, r, radius, k as f64 * h, ust))
        .collect();
    std::array::from_fn(|c| {
        let mut best = f64::NEG_INFINITY;
        for k in 0..DENSE {
            let (prev, here, next) = (
                dense[(k + DENSE - 1) % DENSE][c],
                dense[k][c],
                dense[(k + 1) % DENSE][c],
            );
            best = best.max(here);
            if here >= prev && here >= next {
                let phi = k as f64 * h;
                best = best.max(golden(
                    |x| criteria_at(section, r, radius, x, ust)[c],
                    phi - h,
                    phi + h,
                ));
            }
        }
        best
    })
}

const NAMES: [&str; 4] = ["von Mises", "Tresca", "twin shear", "unified"];

/// Compare the module with the reference on one circle; returns the worst relative deviation.
fn check(section: &Section, r: &Resultants, radius: f64, ust: &UstParams, what: &str) -> f64 {
    let circle = CircleStress::new(section, r, radius);
    let pieces = CriteriaPieces::new(ust);
    let found = circle.maxima(&pieces);
    let bounds = circle.upper_bounds(&pieces);
    let want = reference(section, r, radius, ust);
    let mut worst: f64 = 0.0;
    for c in 0..4 {
        let AngleMax { value, angle } = found[c];
        let scale = want[c].abs().max(f64::MIN_POSITIVE);
        let dev = (value - want[c]).abs() / scale;
        worst = worst.max(dev);
        assert!(
            dev <= TOL,
            "{what}: {} maximum {value:e} against the reference {:e} (relative {dev:e}); {r:?} at r = {radius}, {ust:?}",
            NAMES[c],
            want[c]
        );
        // The reported angle holds the value (independent evaluation there).
        let there = criteria_at(section, r, radius, angle, ust)[c];
        assert!(
            (there - value).abs() <= TOL * scale,
            "{what}: {} at the reported angle {angle} is {there:e}, not {value:e}",
            NAMES[c]
        );
        assert!(
            (0.0..TAU).contains(&angle),
            "{what}: angle {angle} outside [0, 2π)"
        );
        assert!(
            bounds[c] >= value * (1.0 - 1e-15),
            "{what}: {} bound {:e} below the maximum {value:e}",
            NAMES[c],
            bounds[c]
        );
    }
    worst
}

fn random_ust(rng: &mut Rng) -> UstParams {
    UstParams::new(rng.next(), 0.3 + 0.7 * rng.next()).unwrap()
}

/// Resultants of a shaft of outer radius ≈ 15 mm with each term switched on or off.
fn random_resultants(rng: &mut Rng, [n, v, t, m]: [bool; 4]) -> Resultants {
    let on = |x: bool, scale: f64, rng: &mut Rng| if x { scale * rng.sym() } else { 0.0 };
    Resultants {
        n: on(n, 5e4, rng),
        vy: on(v, 2e4, rng),
        vz: on(v, 2e4, rng),
        t: on(t, 300.0, rng),
        my: on(m, 300.0, rng),
        mz: on(m, 300.0, rng),
    }
}

/// Every combination of axial force, transverse shear, torsion and bending, on solid and
/// hollow sections, with random UST parameters: 2 × 15 × 4 circles (and the bores).
#[test]
fn continuous_maximum_matches_the_dense_reference_on_random_sections() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut worst: f64 = 0.0;
    let mut circles = 0;
    for hollow in [false, true] {
        for mask in 1..16u32 {
            let terms = [0, 1, 2, 3].map(|b| mask & (1 << b) != 0);
            for _ in 0..4 {
                let ro = 0.01 + 0.02 * rng.next();
                let section = if hollow {
                    Section::new(ro, ro * (0.2 + 0.7 * rng.next())).unwrap()
                } else {
                    Section::solid(ro).unwrap()
                };
                let r = random_resultants(&mut rng, terms);
                let ust = random_ust(&mut rng);
                let what = format!("terms {terms:?}, hollow {hollow}");
                worst = worst.max(check(&section, &r, section.outer_radius, &ust, &what));
                circles += 1;
                if hollow {
                    worst = worst.max(check(&section, &r, section.inner_radius, &ust, &what));
                    circles += 1;
                }
            }
        }
    }
    println!("{circles} circles, worst relative deviation {worst:e}");
}

/// Nearly balanced states, where two local maxima are close in value or the stress passes
/// near zero (a kink of ρ): the cases a sampled search gets wrong.
#[test]
fn continuous_maximum_of_near_degenerate_states() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let section = Section::new(0.015, 0.006).unwrap();
    let ust = UstParams::new(0.5, 0.8).unwrap();
    for _ in 0..40 {
        let m = 200.0 * rng.sym();
        let angle = TAU * rng.next();
        let r = Resultants {
            // Axial stress about as large as the bending stress: σ(φ) touches zero.
            n: -m.abs() * section.area() * section.outer_radius / section.second_moment()
                * (1.0 + 1e-3 * rng.sym()),
            vy: 5e3 * rng.sym(),
            vz: 5e3 * rng.sym(),
            t: 1e-3 * rng.sym(),
            my: m * angle.cos(),
            mz: m * angle.sin(),
        };
        for radius in [section.outer_radius, section.inner_radius] {
            check(&section, &r, radius, &ust, "near-degenerate");
        }
    }
}

/// Pure torsion: τ = T·r/J everywhere, so VM = √3·τ, Tresca = 2τ, twin shear = 3τ/2 and
/// UST (α = 1) = (2 + b)τ/(1 + b) (branch 1 with σ1 = τ, σ2 = 0, σ3 = −τ).
#[test]
fn pure_torsion_closed_form() {
    let section = Section::new(0.02, 0.01).unwrap();
    let t = 250.0;
    let r = Resultants {
        t,
        ..Default::default()
    };
    for radius in [0.02, 0.01] {
        let tau = t * radius / section.polar_moment();
        for b in [0.0, 0.5, 1.0] {
            let ust = UstParams::new(b, 1.0).unwrap();
            let m = CircleStress::new(&section, &r, radius).maxima(&CriteriaPieces::new(&ust));
            let want = [
                3f64.sqrt() * tau,
                2.0 * tau,
                1.5 * tau,
                (2.0 + b) * tau / (1.0 + b),
            ];
            for c in 0..4 {
                assert!(
                    (m[c].value - want[c]).abs() <= 1e-14 * want[c],
                    "{}: {} against {}",
                    NAMES[c],
                    m[c].value,
                    want[c]
                );
            }
        }
    }
}

/// Pure bending about an oblique axis: the maximum is M·r/I for every criterion (uniaxial)
/// at the fibre φ where σ = s1 cos φ + s2 sin φ peaks, atan2(s2, s1), or at the compressed
/// fibre opposite (α = 1 makes every criterion even in σ).
#[test]
fn pure_bending_closed_form() {
    let section = Section::solid(0.015).unwrap();
    let (my, mz) = (120.0, -70.0);
    let r = Resultants {
        my,
        mz,
        ..Default::default()
    };
    let radius = 0.015;
    let sigma = my.hypot(mz) * radius / section.second_moment();
    let peak = (my * radius).atan2(-mz * radius).rem_euclid(TAU);
    let ust = UstParams::new(0.5, 1.0).unwrap();
    for (c, m) in CircleStress::new(&section, &r, radius)
        .maxima(&CriteriaPieces::new(&ust))
        .iter()
        .enumerate()
    {
        assert!(
            (m.value - sigma).abs() <= 1e-14 * sigma,
            "{}: {} against {sigma}",
            NAMES[c],
            m.value
        );
        // Symmetric criteria (α = 1) peak equally at the compressed fibre, φ + π.
        let off = (m.angle - peak).rem_euclid(std::f64::consts::PI);
        assert!(
            off.min(std::f64::consts::PI - off) <= 1e-7,
            "{}: angle {} against {peak} (mod π)",
            NAMES[c],
            m.angle
        );
    }
}

/// A non-finite stress gives NaN; an unloaded section gives zero.
#[test]
fn nan_and_zero_states() {
    let section = Section::solid(0.015).unwrap();
    let ust = UstParams::new(0.5, 1.0).unwrap();
    let nan = Resultants {
        vy: f64::NAN,
        ..Default::default()
    };
    let pieces = CriteriaPieces::new(&ust);
    let c = CircleStress::new(&section, &nan, 0.015);
    assert!(c.maxima(&pieces).iter().all(|m| m.value.is_nan()));
    assert!(c.upper_bounds(&pieces).iter().all(|b| b.is_nan()));
    let zero = CircleStress::new(&section, &Resultants::default(), 0.015);
    assert!(zero.maxima(&pieces).iter().all(|m| m.value == 0.0));
}

/// `CircleStress::at` is the section's stress at that angle: σ = σx of `stress_at`, τ its
/// tangential shear −τxy sin φ + τxz cos φ. Reference: `section::stress_at` (1e-12 of the
/// largest stress).
#[test]
fn circle_stress_is_the_section_stress() {
    let mut rng = Rng(0x0bad_5eed_1234_5678);
    let section = Section::new(0.02, 0.012).unwrap();
    for _ in 0..50 {
        let r = random_resultants(&mut rng, [true; 4]);
        for radius in [0.02, 0.012] {
            let c = CircleStress::new(&section, &r, radius);
            for k in 0..12 {
                let phi = TAU * k as f64 / 12.0;
                let t = stress_at(&section, &r, radius, phi);
                let (sigma, tau) = c.at(phi);
                let scale = t.amax();
                assert!((sigma - t[(0, 0)]).abs() <= 1e-12 * scale);
                let tangential = -t[(0, 1)] * phi.sin() + t[(0, 2)] * phi.cos();
                assert!((tau - tangential).abs() <= 1e-12 * scale);
            }
        }
    }
}
