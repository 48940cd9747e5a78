//! Tests of the ISO 6336-2:2019 contact stress (`helical_gear_rotor::gear::tooth_strength`)
//! and the ISO 6336-3:2019 root stress (`helical_gear_rotor::gear::root_stress`), and of
//! their FMU outputs `gear.contact_stress`, `gear.contact_safety`, `gear1.root_stress`,
//! `gear2.root_stress`, `gear1.bending_safety`, `gear2.bending_safety`.
//!
//! References: a hand calculation of the paper's pair (m_n = 3 mm, z = 17/60, β = 20°,
//! α_n = 20°, b = 30 mm, no shift, E = 210 GPa, ν = 0.3) from its raw data, with the
//! textbook involute geometry written out here (not `GearGeometry`): the nominal contact
//! stress σH0 of ISO 6336-2 at 126 N·m with every K = 1, and the nominal root stress σF0
//! from the root section's intermediate values. The root section itself against a second
//! method (the fillet generated numerically by the basic rack) and against the published
//! tip-load factors Y_Fa, Y_Sa.

use crate::support::*;

use helical_gear_rotor::gear::root_stress::{
    BendingFactors, LoadPoint, RootSection, VirtualGear, root_stress,
};
use helical_gear_rotor::gear::tooth_strength::{ContactFactors, LoadFactors, contact_stress};
use helical_gear_rotor::spec::gear_geometry::{GearGeometry, GearParams};
use std::f64::consts::PI;

const TORQUE: f64 = 126.0;

/// σH0 [Pa] of the paper's pair at `torque` [N·m] by hand, and the tangential force F_t
/// at the reference circle [N].
fn hand_sigma_h0(torque: f64) -> (f64, f64) {
    let (mn, z1, z2, b) = (3e-3, 17.0, 60.0, 30e-3);
    let (beta, an) = (20f64.to_radians(), 20f64.to_radians());
    let (e, nu) = (2.1e11, 0.3);
    let at = (an.tan() / beta.cos()).atan();
    let bb = (beta.sin() * an.cos()).asin();
    let mt = mn / beta.cos();
    let (d1, d2) = (z1 * mt, z2 * mt);
    let (ra1, ra2) = (d1 / 2.0 + mn, d2 / 2.0 + mn);
    let (rb1, rb2) = (d1 / 2.0 * at.cos(), d2 / 2.0 * at.cos());
    let a = (d1 + d2) / 2.0;
    // No shift: the working pressure angle is α_t.
    let path = (ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt() - a * at.sin();
    let eps_a = path / (std::f64::consts::PI * mt * at.cos());
    let eps_b = b * beta.sin() / (std::f64::consts::PI * mn);
    assert!(
        eps_b >= 1.0,
        "ε_β = {eps_b}: Z_ε and Z_B take their ε_β ≥ 1 forms"
    );
    let z_h = (2.0 * bb.cos() / (at.cos() * at.sin())).sqrt();
    let z_e = (1.0 / (std::f64::consts::PI * 2.0 * (1.0 - nu * nu) / e)).sqrt();
    let z_eps = (1.0 / eps_a).sqrt();
    let z_beta = 1.0 / beta.cos().sqrt();
    let u = z2 / z1;
    let ft = 2.0 * torque / d1;
    (
        z_h * z_e * z_eps * z_beta * (ft / (d1 * b) * (u + 1.0) / u).sqrt(),
        ft,
    )
}

/// The library's σH0 for the normal force of 126 N·m equals the hand value; Z_B = Z_D = 1
/// (ε_β ≥ 1), so σH = σH0 with every K = 1; the load factors scale σH by √(K_A K_Hβ K_Hα).
#[test]
fn nominal_contact_stress_of_the_paper_pair_by_hand() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let f = ContactFactors::new(&g, &[(2.1e11, 0.3); 2]);
    let fn_ = g.tooth_forces(TORQUE).normal;
    let s = contact_stress(fn_, &g, &f, &LoadFactors::default());
    let (want, ft) = hand_sigma_h0(TORQUE);
    println!(
        "σH0 = {:.3} MPa (hand {:.3} MPa), F_t = {ft:.1} N, Z_H {:.4}, Z_E {:.1} √MPa, Z_ε {:.4}, Z_β {:.4}",
        s.nominal / 1e6,
        want / 1e6,
        f.zone,
        f.elasticity / 1e3,
        f.contact_ratio,
        f.helix
    );
    assert!(
        (s.nominal - want).abs() <= 1e-12 * want,
        "{} vs {want}",
        s.nominal
    );
    assert_eq!(f.single_pair, [1.0, 1.0]);
    assert_eq!(s.stress, [s.nominal; 2]);
    let k = LoadFactors {
        application: 1.5,
        face: 1.2,
        transverse: 1.1,
    };
    let scaled = contact_stress(fn_, &g, &f, &k);
    let ratio = scaled.max() / s.max();
    assert!(
        (ratio - (1.5f64 * 1.2 * 1.1).sqrt()).abs() < 1e-14,
        "{ratio}"
    );
    // σH ∝ √F: four times the force, twice the stress.
    let quad = contact_stress(4.0 * fn_, &g, &f, &LoadFactors::default());
    assert!((quad.nominal / s.nominal - 2.0).abs() < 1e-14);
}

/// Through the C ABI at standstill (no unbalance, 126 N·m): `gear.contact_stress` is the
/// hand σH0 at the FMU's `mesh.force`; `gear.contact_safety` = σ_Hlim / σH with the
/// default 1500 MPa; K_A = 1.25 scales the stress by √1.25.
#[test]
fn contact_outputs_through_the_fmu_at_standstill() {
    let run = |k_a: f64| {
        let f = new_fmu();
        assert_eq!(f.set(VR_INPUT_SPEED, 0.0), fmi2OK);
        assert_eq!(f.set(VR_INPUT_TORQUE, TORQUE), fmi2OK);
        assert_eq!(f.set_int(VR_UNBALANCE_MODEL, 0), fmi2OK);
        assert_eq!(f.set(VR_GEAR_APPLICATION_FACTOR, k_a), fmi2OK);
        f.init();
        f.get(&[
            VR_GEAR_CONTACT_STRESS,
            VR_GEAR_CONTACT_SAFETY,
            VR_MESH_FORCE,
        ])
        .unwrap()
    };
    let base = run(1.0);
    let (want, _) = hand_sigma_h0(TORQUE);
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let fn_ = g.tooth_forces(TORQUE).normal;
    println!(
        "FMU at standstill: σH = {:.3} MPa (hand {:.3}), S_H = {:.4}, mesh.force = {:.3} N (T/(r_b1 cos β_b) = {fn_:.3} N)",
        base[0] / 1e6,
        want / 1e6,
        base[1],
        base[2]
    );
    // The static state is solved with the mean mesh stiffness and the force read with
    // k(0): mesh.force is within the stiffness ripple (±3 %) of T/(r_b1 cos β_b), and σH
    // is σH0 at that force, σH0·√(F/F_n).
    assert!(
        (base[2] / fn_ - 1.0).abs() < 0.03,
        "mesh.force {} vs {fn_}",
        base[2]
    );
    let at_force = want * (base[2] / fn_).sqrt();
    assert!(
        (base[0] - at_force).abs() <= 1e-12 * at_force,
        "σH {} vs {at_force}",
        base[0]
    );
    assert_eq!(base[1], 1500e6 / base[0]);
    let scaled = run(1.25);
    assert!((scaled[0] / base[0] - 1.25f64.sqrt()).abs() < 1e-12);
}

/// A load factor below 1, a non-finite one or a non-positive σ_Hlim or σ_Flim is refused
/// with a message naming the parameter, and the instance stays usable: with the value
/// fixed (or, refused when set, left at its start) it initializes, steps and reports
/// finite tooth-strength outputs.
#[test]
fn bad_tooth_strength_parameters_are_refused() {
    for (vr, x, name) in [
        (VR_GEAR_CONTACT_LIMIT, 0.0, "gear.contact_limit"),
        (VR_GEAR_BENDING_LIMIT, 0.0, "gear.bending_limit"),
        (VR_GEAR_BENDING_LIMIT, -500e6, "gear.bending_limit"),
        (VR_GEAR_BENDING_LIMIT, f64::NAN, "gear.bending_limit"),
        (VR_GEAR_FACE_LOAD_FACTOR, 0.9, "gear.face_load_factor"),
        (
            VR_GEAR_TRANSVERSE_LOAD_FACTOR,
            f64::NAN,
            "gear.transverse_load_factor",
        ),
    ] {
        let f = new_fmu();
        let a = api();
        // A non-finite value is refused when set, the others at initialization.
        if f.set(vr, x) == fmi2OK {
            unsafe {
                assert_eq!((a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
                assert_eq!((a.fmi2ExitInitializationMode)(f.c), fmi2Error);
            }
            assert!(f.sink.dump().contains(name), "{name}: {}", f.sink.dump());
            let Some(Start::Real(start)) = variable_by_name(name).map(|v| v.start) else {
                panic!("{name} has a Real start value");
            };
            assert_eq!(f.set(vr, start), fmi2OK);
            let exit = unsafe { (a.fmi2ExitInitializationMode)(f.c) };
            assert!(initialized(exit), "{name} fixed: {}", f.sink.dump());
        } else {
            assert!(!x.is_finite(), "{name} = {x} refused when set");
            assert!(f.sink.dump().contains(name), "{name}: {}", f.sink.dump());
            f.init();
        }
        assert_eq!(f.step(0.0, 1e-4), fmi2OK, "{name}: {}", f.sink.dump());
        let out = f
            .get(&[
                VR_GEAR_CONTACT_STRESS,
                VR_GEAR1_ROOT_STRESS,
                VR_GEAR2_ROOT_STRESS,
                VR_GEAR1_BENDING_SAFETY,
                VR_GEAR2_BENDING_SAFETY,
            ])
            .unwrap();
        assert!(
            out.iter().all(|v| v.is_finite() && *v > 0.0),
            "{name}: {out:?}"
        );
    }
}

fn running(dt: f64) -> Fmu {
    let f = new_fmu();
    assert_eq!(f.set(VR_SOLVER_DT, dt), fmi2OK);
    f.init();
    f
}

/// `mesh.force_peak` is the largest |mesh.force| over the internal steps of a
/// communication step. Reference: a second instance stepped at every internal step
/// (`solver.dt` = 1e-5 s in both), whose |mesh.force| over each group of 10 steps gives the
/// peak of the first's 1e-4 s step (the trajectories agree to rounding of the step size:
/// 1e-9); at one internal step per communication step the peak is |mesh.force| exactly.
/// `gear.dynamic_factor` is the peak over T/(r_b1 cos β_b) by hand.
#[test]
fn tooth_force_peak_and_dynamic_factor_over_a_communication_step() {
    let (coarse, fine) = (running(1e-5), running(1e-5));
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    // By hand: r_b1 = r1 cos α_t, sin β_b = sin β cos α_n.
    let (beta, an) = (20f64.to_radians(), 20f64.to_radians());
    let at = (an.tan() / beta.cos()).atan();
    let rb1 = 17.0 * 3e-3 / beta.cos() / 2.0 * at.cos();
    let f_static = TORQUE / (rb1 * (beta.sin() * an.cos()).asin().cos());
    let (mut worst, mut kv_max) = (0.0f64, 0.0f64);
    for k in 0..200 {
        let t = k as f64 * 1e-4;
        assert_eq!(coarse.step(t, 1e-4), fmi2OK);
        let mut fine_peak = 0.0f64;
        for j in 0..10 {
            assert_eq!(fine.step(t + j as f64 * 1e-5, 1e-5), fmi2OK);
            let v = fine.get(&[VR_MESH_FORCE, VR_MESH_FORCE_PEAK]).unwrap();
            assert_eq!(
                v[1],
                v[0].abs(),
                "one internal step: the peak is |mesh.force|"
            );
            fine_peak = fine_peak.max(v[0].abs());
        }
        let c = coarse
            .get(&[VR_MESH_FORCE, VR_MESH_FORCE_PEAK, VR_GEAR_DYNAMIC_FACTOR])
            .unwrap();
        assert!(c[1] >= c[0].abs());
        worst = worst.max((c[1] - fine_peak).abs() / fine_peak);
        let kv = c[2];
        assert!(
            (kv - c[1] / f_static).abs() <= 1e-12 * kv,
            "K_v {kv} vs {}",
            c[1] / f_static
        );
        kv_max = kv_max.max(kv);
    }
    println!("peak against the fine instance: worst relative {worst:e}; largest K_v {kv_max:.4}");
    assert!(worst <= 1e-9, "{worst}");
    assert!((g.tooth_forces(TORQUE).normal - f_static).abs() <= 1e-12 * f_static);
}

/// No input torque: the dynamic factor is 0 (no static force to compare with).
#[test]
fn dynamic_factor_without_torque_is_zero() {
    let f = new_fmu();
    assert_eq!(f.set(VR_INPUT_TORQUE, 0.0), fmi2OK);
    f.init();
    assert_eq!(f.step(0.0, 1e-4), fmi2OK);
    assert_eq!(f.get(&[VR_GEAR_DYNAMIC_FACTOR]).unwrap()[0], 0.0);
}

// ---- ISO 6336-3:2019 root stress ------------------------------------------------------

/// ρ_fP / m_n of the basic rack (ISO 53 profile A).
const RACK_TIP: f64 = 0.38;

/// A 2-vector rotated by −φ (the gear frame of a gear turned by φ).
fn turned(phi: f64, v: [f64; 2]) -> [f64; 2] {
    [
        phi.cos() * v[0] + phi.sin() * v[1],
        -phi.sin() * v[0] + phi.cos() * v[1],
    ]
}

/// The critical section by a second method: the root fillet generated numerically by
/// the basic rack rolling on the virtual gear's reference circle. In units of m_n, the
/// virtual spur gear of `zn` teeth and shift `x` has its tooth centred on the y axis;
/// the rack's pitch line (x m_n above its datum line) rolls on the reference circle
/// r = z_n/2. The centre of the rack's tip rounding (radius ρ = 0.38, tangent to the tip
/// line h_fP = 1.25 below the datum line and to the flank, whose half-thickness at the
/// datum line is π/4) lies π/4 − (h_fP − ρ) tan α_n − ρ/cos α_n from the rack tooth's
/// centre, the rack tooth half a pitch (π/2) from the gear tooth's centre. With the gear
/// turned by φ the rack has moved r φ, and in the gear frame the centre traces the
/// trochoid C(φ) = R(−φ) (a − r φ, b); the fillet is its offset by ρ away from the
/// rolling point I(φ) = R(−φ) (0, r). Returns (s_Fn, ρ_F, y of the critical section),
/// the section where the fillet's tangent makes 30° with the centreline, from bisection
/// on the tangent's angle and the curvature of the fillet by Richardson-extrapolated
/// central differences.
fn generated_fillet(zn: f64, x: f64) -> (f64, f64, f64) {
    let an = 20f64.to_radians();
    let (hfp, rho, r) = (1.25, RACK_TIP, zn / 2.0);
    let a = PI / 2.0 - (PI / 4.0 - (hfp - rho) * an.tan() - rho / an.cos());
    let b = r + x - (hfp - rho);
    // dC/dφ, from C = R(−φ) p with p = (a − r φ, b) and dp/dφ = (−r, 0).
    let tangent = |phi: f64| {
        let (c, s, u) = (phi.cos(), phi.sin(), a - r * phi);
        [-s * u + c * b - r * c, -c * u - s * b + r * s]
    };
    let fillet = |phi: f64| {
        let c = turned(phi, [a - r * phi, b]);
        let i = turned(phi, [0.0, r]);
        let t = tangent(phi);
        let len = t[0].hypot(t[1]);
        let mut n = [t[1] / len, -t[0] / len];
        if n[0] * (c[0] - i[0]) + n[1] * (c[1] - i[1]) < 0.0 {
            n = [-n[0], -n[1]];
        }
        [c[0] + rho * n[0], c[1] + rho * n[1]]
    };
    // Angle of the tangent with the centreline (the y axis), less 30°.
    let off = |phi: f64| {
        let t = tangent(phi);
        t[0].abs().atan2(t[1].abs()) - PI / 6.0
    };
    // From the bottom of the space (the centre below the rolling point, tangent across
    // the centreline) up the fillet to the first 30° tangent.
    let bottom = a / r;
    let (mut lo, mut hi) = (bottom, bottom);
    while off(hi) > 0.0 {
        lo = hi;
        hi += 1e-3;
        assert!(hi < bottom + 1.0, "no 30° tangent on the fillet");
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if off(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
        if hi - lo < 1e-16 {
            break;
        }
    }
    let phi = 0.5 * (lo + hi);
    let f0 = fillet(phi);
    let derivatives = |h: f64| {
        let (p, m) = (fillet(phi + h), fillet(phi - h));
        let d1 = [(p[0] - m[0]) / (2.0 * h), (p[1] - m[1]) / (2.0 * h)];
        let d2 = [
            (p[0] - 2.0 * f0[0] + m[0]) / (h * h),
            (p[1] - 2.0 * f0[1] + m[1]) / (h * h),
        ];
        (d1, d2)
    };
    // Step in φ [rad]: the h⁴ truncation and the rounding of the second difference balance
    // near 1e-9 of ρ_F here.
    let h = 5e-4;
    let ((a1, a2), (b1, b2)) = (derivatives(h), derivatives(h / 2.0));
    let rich = |c: f64, f: f64| (4.0 * f - c) / 3.0;
    let d1 = [rich(a1[0], b1[0]), rich(a1[1], b1[1])];
    let d2 = [rich(a2[0], b2[0]), rich(a2[1], b2[1])];
    let radius = (d1[0].hypot(d1[1])).powi(3) / (d1[0] * d2[1] - d1[1] * d2[0]).abs();
    (2.0 * f0[0], radius, f0[1])
}

/// The load line by the involute itself, in units of m_n: the virtual gear's right flank
/// (base radius r cos α_n, tooth thickness m_n(π/2 + 2x tan α_n) on the reference circle)
/// unwound from the base circle, P(t) = r_b [(sin λ, cos λ) + t (cos λ, −sin λ)] with
/// λ = ψ_b − t, ψ_b the half-angle of the tooth at the base circle. At the load point
/// |P| = r_en the flank's normal (cos λ, −sin λ) (perpendicular to dP/dt ∝ (sin λ, cos λ))
/// is the load line; it meets the centreline at y = P_y + P_x tan λ. Returns (that y, the
/// load line's angle with the normal to the centreline).
fn load_line(zn: f64, x: f64, load_radius: f64) -> (f64, f64) {
    let an = 20f64.to_radians();
    let r = zn / 2.0;
    let rb = r * an.cos();
    let half_thickness = (PI / 2.0 + 2.0 * x * an.tan()) / 2.0;
    let psi_b = half_thickness / r + (an.tan() - an);
    let t = ((load_radius / rb).powi(2) - 1.0).sqrt();
    let lambda = psi_b - t;
    let p = [
        rb * (lambda.sin() + t * lambda.cos()),
        rb * (lambda.cos() - t * lambda.sin()),
    ];
    assert!((p[0].hypot(p[1]) - load_radius).abs() < 1e-12 * load_radius);
    let normal = [lambda.cos(), -lambda.sin()];
    let y = p[1] - p[0] * normal[1] / normal[0];
    (y, normal[1].abs().atan2(normal[0].abs()))
}

/// The critical section, the fillet radius, the bending arm and the load angle of the
/// closed forms (`BendingFactors::new`) against the generated fillet and the involute
/// (`generated_fillet`, `load_line`), for the paper's helical pair (virtual gears of
/// z_n = 20.17 and 71.21) and a spur pair with profile shifts +0.3 / −0.3. The virtual
/// gear's data are formed here from the gear data; the load point is the outer point of
/// single pair tooth contact of the virtual pair, (ε_αn − 1) normal base pitches inward
/// from the tip along the line of action.
#[test]
fn root_section_against_the_generated_fillet() {
    let spur = GearParams {
        teeth: [20, 50],
        helix_angle: 0.0,
        profile_shift: [0.3, -0.3],
        ..GearParams::paper()
    };
    let mut worst = [0.0f64; 4];
    for p in [GearParams::paper(), spur] {
        let g = GearGeometry::new(&p).unwrap();
        let f = BendingFactors::new(&g);
        let (beta, an) = (p.helix_angle, p.normal_pressure_angle);
        let bb = (beta.sin() * an.cos()).asin();
        let eps_an = g.transverse_contact_ratio / bb.cos().powi(2);
        for i in 0..2 {
            let (zn, x) = (
                f64::from(p.teeth[i]) / (bb.cos().powi(2) * beta.cos()),
                p.profile_shift[i],
            );
            let (chord, radius, section) = generated_fillet(zn, x);
            let rb = zn / 2.0 * an.cos();
            let tip = zn / 2.0 + 1.0 + x;
            let along = (tip * tip - rb * rb).sqrt() - PI * an.cos() * (eps_an - 1.0);
            let (crossing, angle) = load_line(zn, x, along.hypot(rb));
            let arm = crossing - section;
            let r = &f.root[i];
            let m = p.normal_module;
            let rel = [
                (r.chord / m - chord) / chord,
                (r.fillet_radius / m - radius) / radius,
                (r.bending_arm / m - arm) / arm,
                r.load_angle - angle,
            ];
            println!(
                "z_n = {zn:.3}, x = {x}: s_Fn/m_n {chord:.9} ({:+.1e}), ρ_F/m_n {radius:.9} \
                 ({:+.1e}), h_Fe/m_n {arm:.9} ({:+.1e}), α_Fen {:.6}° ({:+.1e} rad)",
                rel[0],
                rel[1],
                rel[2],
                angle.to_degrees(),
                rel[3]
            );
            for (w, e) in worst.iter_mut().zip(rel) {
                *w = w.max(e.abs());
            }
        }
    }
    println!(
        "worst: s_Fn {:.1e}, ρ_F {:.1e}, h_Fe {:.1e}, α_Fen {:.1e} rad",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst[0] < 1e-12, "s_Fn {}", worst[0]);
    assert!(worst[1] < 1e-8, "ρ_F {}", worst[1]);
    assert!(worst[2] < 1e-12, "h_Fe {}", worst[2]);
    assert!(worst[3] < 1e-13, "α_Fen {}", worst[3]);
}

/// The tip-load form and stress correction factors Y_Fa, Y_Sa (`LoadPoint::Tip`) of
/// spur gears (α_n = 20°, ha* = 1, c* = 0.25, ρ_fP = 0.38 m_n, x = 0) against the table
/// of ISO 6336-3 / DIN 3990 charts as reproduced in textbooks (read from the charts to
/// two or three figures): within 1 %.
#[test]
fn tip_load_factors_against_the_published_table() {
    let table = [
        (17, 2.97, 1.52),
        (20, 2.80, 1.55),
        (25, 2.62, 1.59),
        (30, 2.52, 1.625),
        (40, 2.40, 1.67),
        (50, 2.32, 1.70),
        (60, 2.28, 1.73),
        (100, 2.18, 1.79),
    ];
    let mn = 1e-3;
    let mut worst = 0.0f64;
    for (z, y_fa, y_sa) in table {
        let z = f64::from(z);
        let v = VirtualGear {
            teeth: z,
            normal_module: mn,
            pressure_angle: 20f64.to_radians(),
            rack_dedendum: 1.25 * mn,
            rack_tip_radius: RACK_TIP * mn,
            profile_shift: 0.0,
            tip_diameter: (z + 2.0) * mn,
        };
        let r = RootSection::new(&v, LoadPoint::Tip);
        let (df, ds) = (r.form / y_fa - 1.0, r.stress_correction / y_sa - 1.0);
        println!(
            "z = {z}: Y_Fa {:.4} (table {y_fa}, {:+.2} %), Y_Sa {:.4} (table {y_sa}, {:+.2} %)",
            r.form,
            100.0 * df,
            r.stress_correction,
            100.0 * ds
        );
        worst = worst.max(df.abs()).max(ds.abs());
    }
    println!("largest deviation from the table: {:.2} %", 100.0 * worst);
    assert!(worst < 0.01, "{worst}");
}

/// The paper's pair at 126 N·m with every K = 1: σF0 = F_t/(b m_n) Y_F Y_S Y_β by hand from
/// the root section's s_Fn, ρ_F, h_Fe, α_Fen (Y_F, Y_S written out), with F_t = T/r1 and
/// Y_β = (1 − ε_β β/120°)/cos³β (2019 edition; ε_β taken as 1) from the raw gear data;
/// K_A, K_Hβ, K_Hα scale it by K_A K_Hβ^N_F K_Hα with N_F from b/h = 30/6.75.
#[test]
fn nominal_root_stress_of_the_paper_pair_by_hand() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let f = BendingFactors::new(&g);
    let fn_ = g.tooth_forces(TORQUE).normal;
    let s = root_stress(fn_, &g, &f, &LoadFactors::default());
    let (mn, b, beta, an) = (3e-3, 30e-3, 20f64.to_radians(), 20f64.to_radians());
    let d1 = 17.0 * mn / beta.cos();
    let ft = 2.0 * TORQUE / d1;
    let eps_b = b * beta.sin() / (PI * mn);
    assert!(eps_b > 1.0, "ε_β = {eps_b}");
    let y_beta = (1.0 - 20.0 / 120.0) / beta.cos().powi(3);
    for (i, (r, &sigma)) in f.root.iter().zip(&s).enumerate() {
        let y_f =
            6.0 * (r.bending_arm / mn) * r.load_angle.cos() / ((r.chord / mn).powi(2) * an.cos());
        let l = r.chord / r.bending_arm;
        let q_s = r.chord / (2.0 * r.fillet_radius);
        let y_s = (1.2 + 0.13 * l) * q_s.powf(1.0 / (1.21 + 2.3 / l));
        let want = ft / (b * mn) * y_f * y_s * y_beta;
        println!(
            "gear {}: Y_F {y_f:.4}, Y_S {y_s:.4} (q_s {q_s:.3}), Y_β {y_beta:.4}, σF0 = {:.2} MPa \
             (hand {:.2} MPa), S_F = {:.3} at σ_Flim = 500 MPa (Y_ST = 2); s_Fn {:.4} mm, \
             ρ_F {:.4} mm, h_Fe {:.4} mm, α_Fen {:.3}°",
            i + 1,
            sigma / 1e6,
            want / 1e6,
            500e6 * 2.0 / sigma,
            r.chord * 1e3,
            r.fillet_radius * 1e3,
            r.bending_arm * 1e3,
            r.load_angle.to_degrees()
        );
        assert!((sigma - want).abs() <= 1e-12 * want, "{} vs {want}", sigma);
        assert!((f.form[i] - y_f).abs() <= 1e-14 * y_f);
        assert!((f.stress_correction[i] - y_s).abs() <= 1e-14 * y_s);
    }
    assert!((f.helix - y_beta).abs() < 1e-15, "{} vs {y_beta}", f.helix);
    println!(
        "F_t = {ft:.1} N; the 2006 edition's Y_β = {:.4}",
        1.0 - 20.0 / 120.0
    );
    let bh: f64 = 30.0 / 6.75;
    let n_f = bh * bh / (1.0 + bh + bh * bh);
    assert!((f.face_load_exponent - n_f).abs() < 1e-15);
    let k = LoadFactors {
        application: 1.5,
        face: 1.2,
        transverse: 1.1,
    };
    let scaled = root_stress(fn_, &g, &f, &k);
    for i in 0..2 {
        let ratio = scaled[i] / s[i];
        let want = 1.5 * 1.2f64.powf(n_f) * 1.1;
        assert!((ratio - want).abs() < 1e-14, "{ratio} vs {want}");
    }
    // σF ∝ F.
    let double = root_stress(2.0 * fn_, &g, &f, &LoadFactors::default());
    assert_eq!(double, [2.0 * s[0], 2.0 * s[1]]);
}

/// Through the C ABI at standstill (no unbalance, 126 N·m): `gear1.root_stress` and
/// `gear2.root_stress` are the library's σF of the pair at the FMU's `mesh.force`,
/// `gear1.bending_safety`, `gear2.bending_safety` = σ_Flim Y_ST / σF with the default
/// 500 MPa and Y_ST = 2; `gear.bending_limit` = 400 MPa scales the safeties by 0.8 and
/// leaves the stresses.
#[test]
fn root_outputs_through_the_fmu_at_standstill() {
    let run = |limit: Option<f64>| {
        let f = new_fmu();
        assert_eq!(f.set(VR_INPUT_SPEED, 0.0), fmi2OK);
        assert_eq!(f.set(VR_INPUT_TORQUE, TORQUE), fmi2OK);
        assert_eq!(f.set_int(VR_UNBALANCE_MODEL, 0), fmi2OK);
        if let Some(l) = limit {
            assert_eq!(f.set(VR_GEAR_BENDING_LIMIT, l), fmi2OK);
        }
        f.init();
        f.get(&[
            VR_GEAR1_ROOT_STRESS,
            VR_GEAR2_ROOT_STRESS,
            VR_GEAR1_BENDING_SAFETY,
            VR_GEAR2_BENDING_SAFETY,
            VR_MESH_FORCE,
        ])
        .unwrap()
    };
    let base = run(None);
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let want = root_stress(
        base[4],
        &g,
        &BendingFactors::new(&g),
        &LoadFactors::default(),
    );
    println!(
        "FMU at standstill: σF1 = {:.3} MPa, σF2 = {:.3} MPa, S_F1 = {:.4}, S_F2 = {:.4}, \
         mesh.force = {:.3} N",
        base[0] / 1e6,
        base[1] / 1e6,
        base[2],
        base[3],
        base[4]
    );
    for i in 0..2 {
        assert!(
            (base[i] - want[i]).abs() <= 1e-12 * want[i],
            "σF{} {} vs {}",
            i + 1,
            base[i],
            want[i]
        );
        assert_eq!(base[2 + i], 500e6 * 2.0 / base[i]);
    }
    let lower = run(Some(400e6));
    assert_eq!(&lower[..2], &base[..2]);
    for i in 0..2 {
        assert_eq!(lower[2 + i], 400e6 * 2.0 / lower[i]);
        assert!((lower[2 + i] / base[2 + i] - 0.8).abs() < 1e-15);
    }
}

/// No input torque at standstill: the root stresses are 0 and the bending safeties the
/// capped largest double, as `gear.contact_safety`.
#[test]
fn unloaded_pair_has_the_capped_bending_safety() {
    let f = new_fmu();
    assert_eq!(f.set(VR_INPUT_SPEED, 0.0), fmi2OK);
    assert_eq!(f.set(VR_INPUT_TORQUE, 0.0), fmi2OK);
    assert_eq!(f.set_int(VR_UNBALANCE_MODEL, 0), fmi2OK);
    f.init();
    let v = f
        .get(&[
            VR_GEAR1_ROOT_STRESS,
            VR_GEAR2_ROOT_STRESS,
            VR_GEAR1_BENDING_SAFETY,
            VR_GEAR2_BENDING_SAFETY,
            VR_GEAR_CONTACT_SAFETY,
        ])
        .unwrap();
    assert_eq!(v, [0.0, 0.0, f64::MAX, f64::MAX, f64::MAX]);
}
