//! Integration tests of the stress recovery along the shafts (`src/strength/shaft.rs`).
//! Each test names its independent reference and tolerance.
//!
//! References: elementary strength of materials (τ = T·r/J = 16T/(πd³), σ = M·c/I + N/A,
//! Mohr's circle for the plane state (σ, τ)), statics of statically determinate beams
//! (cantilever; simply supported shafts with a point force and a point moment), and the
//! physical rule "tension on the convex side". The Timoshenko element with the
//! interdependent interpolation is exact for nodal loads (constant shear, linear moment),
//! so those cases are checked to round-off.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::f64::consts::PI;

use faer::Mat;
use faer::prelude::Solve;
use helical_gear_rotor::dof::{self, global_dof};
use helical_gear_rotor::spec::{BearingSpec, ElementSpec, Material, ShaftSpec};
use helical_gear_rotor::strength::criteria::{self as criteria, UstParams};
use helical_gear_rotor::strength::section::stress_at;
use helical_gear_rotor::strength::shaft::{
    ShaftStress, StressError, StressField, StressOptions, StressPoint, section_resultants,
    shaft_criteria, stress_field, stress_maxima,
};
use helical_gear_rotor::structure::timoshenko::TimoshenkoElement;
use helical_gear_rotor::{RotorModel, RotorSpec};
use nalgebra::{SMatrix, SVector, Vector3};

// ---------------------------------------------------------------------------------------
// Allocation counter (per thread, so parallel tests do not disturb each other).
// ---------------------------------------------------------------------------------------

struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// Solve K q = F with faer's dense LU (partial pivoting).
fn solve(k: &Mat<f64>, f: &[f64]) -> Vec<f64> {
    let rhs = Mat::from_fn(f.len(), 1, |i, _| f[i]);
    let x = k.partial_piv_lu().solve(&rhs);
    (0..f.len()).map(|i| x[(i, 0)]).collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Principal stresses of the plane state [[σ, τ], [τ, 0]] (Mohr's circle), σ2 = 0.
fn mohr(sigma: f64, tau: f64) -> [f64; 3] {
    let r = (0.25 * sigma * sigma + tau * tau).sqrt();
    [0.5 * sigma + r, 0.0, 0.5 * sigma - r]
}

fn paper_element(length: f64) -> TimoshenkoElement {
    TimoshenkoElement::new(
        &ElementSpec {
            length,
            outer_radius: 0.015,
            inner_radius: 0.0,
        },
        &Material::paper_steel(),
    )
}

/// A cantilever element clamped at node a: solve K_bb q_b = F_b, return the 12 DOFs.
fn cantilever(el: &TimoshenkoElement, tip_load: [f64; 6]) -> SVector<f64, 12> {
    let k = el.stiffness();
    let kbb: SMatrix<f64, 6, 6> = k.fixed_view::<6, 6>(6, 6).into_owned();
    let qb = kbb.lu().solve(&SVector::<f64, 6>::from(tip_load)).unwrap();
    let mut q = SVector::<f64, 12>::zeros();
    q.fixed_rows_mut::<6>(6).copy_from(&qb);
    q
}

// ---------------------------------------------------------------------------------------
// Closed-form principal stresses of the shaft state
// ---------------------------------------------------------------------------------------

/// `shaft_criteria` (Mohr's circle) against the general symmetric solver
/// `criteria::evaluate` on states [[σ, τxy, τxz], [τxy, 0, 0], [τxz, 0, 0]] spanning
/// pure shear, uniaxial, tension- and compression-dominated, tiny shear and mixed
/// magnitudes (deterministic pseudo-random). Reference: the second method; tolerance
/// 1e-12 × the largest entry for principal stresses and all criteria (b, α varied).
#[test]
fn closed_form_criteria_match_general_solver() {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut states = vec![
        [0.0, 0.0, 0.0],
        [300e6, 0.0, 0.0],
        [-300e6, 0.0, 0.0],
        [0.0, 50e6, 0.0],
        [0.0, 30e6, -40e6],
        [500e6, 1e-3, 0.0],
        [-500e6, 0.0, 2e-3],
    ];
    for _ in 0..2000 {
        let scale = 10f64.powf(6.0 + 3.0 * next().abs());
        let shear = 10f64.powf(-6.0 * next().abs());
        states.push([
            scale * next(),
            scale * shear * next(),
            scale * shear * next(),
        ]);
    }
    for (k, [s, txy, txz]) in states.into_iter().enumerate() {
        let params = UstParams::new(0.5 * (1.0 + next()), 0.55 + 0.45 * next().abs()).unwrap();
        let general = criteria::evaluate(
            &criteria::stress_tensor(s, 0.0, 0.0, txy, 0.0, txz),
            &params,
        );
        let closed = shaft_criteria(s, txy, txz, &params);
        let tol = 1e-12 * s.abs().max(txy.abs()).max(txz.abs());
        let pairs = [
            (closed.principal[0], general.principal[0]),
            (closed.principal[1], general.principal[1]),
            (closed.principal[2], general.principal[2]),
            (closed.von_mises, general.von_mises),
            (closed.tresca, general.tresca),
            (closed.twin_shear, general.twin_shear),
            (closed.unified, general.unified),
        ];
        for (i, (c, g)) in pairs.into_iter().enumerate() {
            assert!((c - g).abs() <= tol, "state {k} quantity {i}: {c} vs {g}");
        }
    }
    assert!(
        shaft_criteria(f64::NAN, 0.0, 0.0, &UstParams::new(0.5, 1.0).unwrap())
            .von_mises
            .is_nan()
    );
}

// ---------------------------------------------------------------------------------------
// Resultant signs: cantilevers (element level, exact)
// ---------------------------------------------------------------------------------------

/// Cantilever of length L clamped at x = 0, tip load P along +y. Reference: statics,
/// Mz(x) = P(L − x) on the +x face, Vy = P; the beam bends toward +y, so its convex side
/// is −y and the root fibre there is in tension σ = P·L·c/I (compression at +y).
/// Tolerance 1e-9 relative (the element is exact for a tip load).
#[test]
fn cantilever_in_xy_plane_tension_on_convex_side() {
    let (l, p) = (0.4, 1500.0);
    let el = paper_element(l);
    let q = cantilever(&el, [0.0, p, 0.0, 0.0, 0.0, 0.0]);
    assert!(q[7] > 0.0, "tip moves toward +y");
    let sec = el.section;
    let (c, i) = (sec.outer_radius, sec.second_moment());
    for xi in [0.0, 0.25, 0.5, 1.0] {
        let r = section_resultants(&el, xi, &q);
        let m = p * l * (1.0 - xi);
        assert!(
            (r.mz - m).abs() <= 1e-9 * p * l,
            "Mz({xi}) = {} vs {m}",
            r.mz
        );
        assert!(rel(r.vy, p) < 1e-9, "Vy = {}", r.vy);
        assert!(r.my.abs() < 1e-9 * p * l && r.vz.abs() < 1e-9 * p);
        assert!(r.n.abs() < 1e-9 * p && r.t.abs() < 1e-9 * p * l);
    }
    let root = section_resultants(&el, 0.0, &q);
    let convex = stress_at(&sec, &root, c, PI)[(0, 0)]; // y = −c
    let concave = stress_at(&sec, &root, c, 0.0)[(0, 0)]; // y = +c
    let hand = p * l * c / i;
    assert!(rel(convex, hand) < 1e-9, "{convex} vs {hand}");
    assert!(rel(concave, -hand) < 1e-9, "{concave} vs {}", -hand);
}

/// Same in the x–z plane: tip load P along +z. Statics: My(x) = −P(L − x) on the +x face
/// (moment of the tip load about the cut: (L−x)x̂ × Pẑ = −P(L−x)ŷ), Vz = P; convex side −z
/// in tension P·L·c/I. Tolerance 1e-9 relative.
#[test]
fn cantilever_in_xz_plane_tension_on_convex_side() {
    let (l, p) = (0.3, 2200.0);
    let el = paper_element(l);
    let q = cantilever(&el, [0.0, 0.0, p, 0.0, 0.0, 0.0]);
    assert!(q[8] > 0.0, "tip moves toward +z");
    let sec = el.section;
    let (c, i) = (sec.outer_radius, sec.second_moment());
    for xi in [0.0, 0.5, 0.75, 1.0] {
        let r = section_resultants(&el, xi, &q);
        let m = -p * l * (1.0 - xi);
        assert!(
            (r.my - m).abs() <= 1e-9 * p * l,
            "My({xi}) = {} vs {m}",
            r.my
        );
        assert!(rel(r.vz, p) < 1e-9, "Vz = {}", r.vz);
        assert!(r.mz.abs() < 1e-9 * p * l && r.vy.abs() < 1e-9 * p);
    }
    let root = section_resultants(&el, 0.0, &q);
    let convex = stress_at(&sec, &root, c, 1.5 * PI)[(0, 0)]; // z = −c
    let concave = stress_at(&sec, &root, c, 0.5 * PI)[(0, 0)]; // z = +c
    let hand = p * l * c / i;
    assert!(rel(convex, hand) < 1e-9, "{convex} vs {hand}");
    assert!(rel(concave, -hand) < 1e-9, "{concave} vs {}", -hand);
}

/// Tip axial force and torque on the cantilever: N = Fx (tension for +Fx at the free
/// end), T = Tx. Reference: statics. Tolerance 1e-9 relative.
#[test]
fn cantilever_axial_force_and_torque() {
    let el = paper_element(0.25);
    let q = cantilever(&el, [4000.0, 0.0, 0.0, 90.0, 0.0, 0.0]);
    for xi in [0.0, 0.5, 1.0] {
        let r = section_resultants(&el, xi, &q);
        assert!(rel(r.n, 4000.0) < 1e-9, "N = {}", r.n);
        assert!(rel(r.t, 90.0) < 1e-9, "T = {}", r.t);
    }
}

// ---------------------------------------------------------------------------------------
// Assembled models
// ---------------------------------------------------------------------------------------

/// Pure torsion of the paper's shaft 1 (r = 15 mm, alone): 126 N·m on θx of node 1,
/// reacted by a torsional restraint (bearing ktt) at node 9. Reference: τ = 16T/(πd³) =
/// 23.77 MPa at the surface of every element (all eight carry the torque); the state is pure
/// shear, σ1 = τ, σ2 = 0, σ3 = −τ, von Mises √3τ, Tresca 2τ. Tolerance 1e-9 relative.
#[test]
fn pure_torsion_of_the_paper_shaft() {
    let mut spec = RotorSpec::paper().single_shaft(0);
    spec.unbalances.clear();
    let end = spec.bearings.iter_mut().find(|b| b.node == 9).unwrap();
    end.ktt = 1.0e5;
    let model = RotorModel::new(&spec).unwrap();
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::THETA_X)] = 126.0;
    let q = solve(&model.stiffness, &f);
    let field = stress_field(&model, &q, &StressOptions::default()).unwrap();
    let tau = 16.0 * 126.0 / (PI * 0.03_f64.powi(3));
    assert!((tau - 23.77e6).abs() < 0.005e6, "hand τ = {tau}");
    assert_eq!(field.points.len(), 8 * 3 * 16);
    let elements: std::collections::BTreeSet<usize> =
        field.points.iter().map(|p| p.site.element).collect();
    assert_eq!(elements.len(), 8);
    for p in &field.points {
        let [s1, s2, s3] = p.criteria.principal;
        assert!(rel(s1, tau) < 1e-9, "σ1 = {s1} at {p:?}");
        assert!(s2.abs() < 1e-9 * tau && rel(s3, -tau) < 1e-9);
        assert!(rel(p.criteria.von_mises, 3f64.sqrt() * tau) < 1e-9);
        assert!(rel(p.criteria.tresca, 2.0 * tau) < 1e-9);
    }
    assert!(rel(field.maxima.tresca.value, 2.0 * tau) < 1e-9);
}

/// Hollow shaft in torsion: both surfaces are evaluated, τ = T·r/J with
/// J = π(ro⁴ − ri⁴)/2 at r = ro and r = ri. Reference: elementary torsion. Tolerance 1e-9.
#[test]
fn hollow_shaft_has_inner_surface_points() {
    let (ro, ri, t) = (0.02, 0.012, 300.0);
    let mut shaft = ShaftSpec::uniform(Material::paper_steel(), 0.6, ro, 4);
    for e in &mut shaft.elements {
        e.inner_radius = ri;
    }
    shaft.speed_ratio = Some(1.0);
    let spec = RotorSpec {
        shafts: vec![shaft],
        disks: vec![],
        bearings: vec![
            BearingSpec {
                node: 1,
                kyy: 1e8,
                kzz: 1e8,
                kxx: 1e8,
                ..BearingSpec::default()
            },
            BearingSpec {
                node: 5,
                kyy: 1e8,
                kzz: 1e8,
                ktt: 1e5,
                ..BearingSpec::default()
            },
        ],
        axial_stops: vec![],
        load_coupling: None,
        drive_node: 1,
        gear_pair: None,
        unbalances: vec![],
        drive: Default::default(),
    };
    let model = RotorModel::new(&spec).unwrap();
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::THETA_X)] = t;
    let q = solve(&model.stiffness, &f);
    let field = stress_field(&model, &q, &StressOptions::default()).unwrap();
    assert_eq!(field.points.len(), 4 * 3 * 2 * 16);
    let j = PI / 2.0 * (ro.powi(4) - ri.powi(4));
    for p in &field.points {
        assert!(p.site.radius == ro || p.site.radius == ri);
        let tau = t * p.site.radius / j;
        assert!(rel(p.criteria.principal[0], tau) < 1e-9, "{p:?}");
    }
    assert_eq!(
        field.points.iter().filter(|p| p.site.radius == ri).count(),
        192
    );
    assert_eq!(field.maxima.von_mises.site.radius, ro);
}

/// A simply supported shaft (paper shaft, 8 elements, bearings at nodes 1 and 9) with an
/// axial pull, a torque and a lateral force at midspan in both planes:
///   Fx = −5 kN at node 1 and an axial stop at node 9 → N = +5 kN (tension) everywhere;
///   T = 300 N·m at node 1, restrained at node 9 (ktt) → T = 300 N·m everywhere;
///   (Fy, Fz) = (2, −2) kN at node 5 (x = L/2) → |M| = |F|·L/4 at midspan.
/// Reference (hand): the shaft bows toward the load direction (+y, −z), so the fibre on that
/// side, φ = 7π/4, is in tension: σ = N/A + |M|c/I; there the transverse shear vanishes
/// (V ∥ position vector), τ = T·c/J; principal stresses from Mohr's circle, von Mises
/// √(σ² + 3τ²), Tresca √(σ² + 4τ²). Tolerance 1e-9 relative (exact for nodal loads).
#[test]
fn axial_bending_torsion_combined() {
    let mut spec = RotorSpec::paper().single_shaft(0);
    spec.unbalances.clear();
    spec.axial_stops[0].node = 9;
    spec.bearings.iter_mut().find(|b| b.node == 9).unwrap().ktt = 1e5;
    let model = RotorModel::new(&spec).unwrap();
    let (fx, t, fy, fz) = (-5000.0, 300.0, 2000.0, -2000.0);
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::X)] = fx;
    f[global_dof(1, dof::THETA_X)] = t;
    f[global_dof(5, dof::Y)] = fy;
    f[global_dof(5, dof::Z)] = fz;
    let q = solve(&model.stiffness, &f);
    let angles = 16;
    let field = stress_field(
        &model,
        &q,
        &StressOptions {
            angles,
            ..StressOptions::default()
        },
    )
    .unwrap();
    let (c, l) = (0.015, 1.0);
    let a = PI * c * c;
    let i = PI / 4.0 * c.powi(4);
    let m = fy.hypot(fz) * l / 4.0;
    let sigma = -fx / a + m * c / i;
    let tau = t * c / (2.0 * i);
    let hand = mohr(sigma, tau);
    let phi = 7.0 * PI / 4.0;
    // Element 3 (nodes 4–5) at ξ = 1 and element 4 (nodes 5–6) at ξ = 0: the midspan faces.
    for (element, station) in [(3usize, 1.0), (4, 0.0)] {
        let p = field
            .points
            .iter()
            .find(|p| {
                p.site.element == element
                    && p.site.station == station
                    && (p.site.angle - phi).abs() < 1e-12
            })
            .unwrap();
        assert!((p.site.position - 0.5).abs() < 1e-12);
        for (k, (fe, hv)) in p.criteria.principal.iter().zip(hand).enumerate() {
            assert!((fe - hv).abs() < 1e-9 * sigma, "σ{} = {fe} vs {hv}", k + 1);
        }
        let vm = (sigma * sigma + 3.0 * tau * tau).sqrt();
        let tr = (sigma * sigma + 4.0 * tau * tau).sqrt();
        assert!(rel(p.criteria.von_mises, vm) < 1e-9);
        assert!(rel(p.criteria.tresca, tr) < 1e-9);
    }
    // The midspan tension fibre is the most stressed point of the shaft.
    let max = field.maxima.von_mises;
    assert!((max.site.position - 0.5).abs() < 1e-12 && (max.site.angle - phi).abs() < 1e-12);
}

// ---------------------------------------------------------------------------------------
// The paper's standstill load case against beam theory
// ---------------------------------------------------------------------------------------

/// Bending moments (My, Mz) on the +x face just left and right of x = a of a shaft simply
/// supported at x = 0 and x = L (lateral reactions only) under a force F and a moment M at
/// x = a. Statics of the left part: Mz(x) = Σ[(x − xi)·Fyi − Mzi], My(x) = −Σ[(x − xi)·Fzi + Myi].
fn simply_supported(l: f64, a: f64, f: Vector3<f64>, m: Vector3<f64>) -> [[f64; 2]; 2] {
    // Reactions at x = 0 from Σ moments about x = L.
    let r0y = -(f.y * (l - a) - m.z) / l;
    let r0z = -(f.z * (l - a) + m.y) / l;
    let left = [-a * r0z, a * r0y];
    let right = [left[0] - m.y, left[1] - m.z];
    [left, right]
}

/// Hand criteria (von Mises, Tresca, twin-shear, UST b = ½, α = 1) for σ ≥ 0 and τ at the
/// critical fibre: Mohr's circle σ1,3 = σ/2 ± R, σ2 = 0 (τ12 ≥ τ23 branch since σ ≥ 0).
fn hand_criteria(sigma: f64, tau: f64) -> [f64; 4] {
    let r = (0.25 * sigma * sigma + tau * tau).sqrt();
    [
        (sigma * sigma + 3.0 * tau * tau).sqrt(),
        2.0 * r,
        0.25 * sigma + 1.5 * r,
        sigma / 6.0 + 5.0 / 3.0 * r,
    ]
}

/// One face of a gear section: side, σ and τ at the critical fibre, hand criteria.
type Face = (&'static str, f64, f64, [f64; 4]);

struct Hand {
    /// Per shaft: the largest of each criterion over both faces of the gear section.
    criteria: [[f64; 4]; 2],
    /// Per shaft: both faces of the gear section.
    faces: [[Face; 2]; 2],
}

/// Beam-theory hand calculation of the paper's standstill case (126 N·m, mean mesh).
fn standstill_hand(model: &RotorModel, torque: f64) -> Hand {
    let mesh = model.mesh.as_ref().unwrap();
    let g = &mesh.geometry;
    let tf = g.tooth_forces(torque);
    let (ft, fr, fa) = (tf.tangential, tf.radial, tf.axial);
    let rw = g.working_pitch_radius;
    // Force of gear 2 on gear 1 at the pitch point P = O1 + rw1·ŷ (centre line along +y):
    // −Ft along z resists the drive torque +T about +x; −Fr pushes gear 1 away from gear 2;
    // axial +Fa: gear 1 is right hand, so at P its tooth line runs along (cos β, 0, sin β)
    // and the flank normal opposing −z is (sin β, 0, −cos β) (thrust rule of the driver: curl
    // the right hand's fingers in the sense of rotation, the thumb gives the thrust).
    let f1 = Vector3::new(fa, -fr, -ft);
    let m1 = Vector3::new(0.0, rw[0], 0.0).cross(&f1);
    let f2 = -f1;
    let m2 = Vector3::new(0.0, -rw[1], 0.0).cross(&f2);
    assert!(
        (m1.x + torque).abs() < 1e-9 * torque,
        "gear 1 torque {}",
        m1.x
    );
    let torque2 = torque * g.base_radius[1] / g.base_radius[0];
    assert!(
        (m2.x.abs() - torque2).abs() < 1e-9 * torque2,
        "gear 2 torque {}",
        m2.x
    );
    let spec = &model.spec;
    let gp = spec.gear_pair.as_ref().unwrap();
    let c = 0.015;
    let (area, i) = (PI * c * c, PI / 4.0 * c.powi(4));
    let mut criteria = [[0.0; 4]; 2];
    let mut faces = [[("", 0.0, 0.0, [0.0; 4]); 2]; 2];
    for (s, (node, f, m)) in [(gp.gear1_node, f1, m1), (gp.gear2_node, f2, m2)]
        .into_iter()
        .enumerate()
    {
        let first = *spec.shaft_nodes(s).start();
        let els = &spec.shafts[s].elements;
        let a: f64 = els[..node - first].iter().map(|e| e.length).sum();
        let l: f64 = els.iter().map(|e| e.length).sum();
        let [left, right] = simply_supported(l, a, f, m);
        // Shaft 1: axial stop and drive at node 1 (left of the gear) → N and T on the left.
        // Shaft 2: axial stop at node 10 (left) → N on the left; load coupling at node 18
        // (right) → T·rb2/rb1 on the right.
        let (t_left, t_right) = if s == 0 {
            (torque, 0.0)
        } else {
            (0.0, torque2)
        };
        for (face, (side, mb, n, t)) in faces[s]
            .iter_mut()
            .zip([("left", left, fa, t_left), ("right", right, 0.0, t_right)])
        {
            let sigma = mb[0].hypot(mb[1]) * c / i + n.abs() / area;
            let tau = t.abs() * c / (2.0 * i);
            *face = (side, sigma, tau, hand_criteria(sigma, tau));
        }
        let [(.., left_crit), (.., right_crit)] = faces[s];
        criteria[s] = std::array::from_fn(|k| left_crit[k].max(right_crit[k]));
    }
    Hand { criteria, faces }
}

fn standstill_field(angles: usize) -> (RotorModel, StressField) {
    let mut spec = RotorSpec::paper();
    spec.unbalances.clear();
    let model = RotorModel::new(&spec).unwrap();
    let k = &model.stiffness + &model.mean_mesh_stiffness();
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::THETA_X)] = 126.0;
    let q = solve(&k, &f);
    let options = StressOptions {
        angles,
        ..StressOptions::default()
    };
    let field = stress_field(&model, &q, &options).unwrap();
    (model, field)
}

/// The paper's standstill case: 126 N·m on θx of node 1, no unbalance, the mean mesh
/// stiffness; (K + K_mesh) q = F (the settled response). Reference: beam theory on simply
/// supported shafts (two lateral supports per shaft → statically determinate, independent
/// of the bearing stiffness), tooth forces Ft, Fr, Fa at the pitch point of each gear (Fa·r_w
/// a concentrated moment), N = Fa between the axial stop and the gear, T on shaft 1 between
/// node 1 and gear 1 and T·rb2/rb1 on shaft 2 between gear 2 and node 18; σ = |M|c/I + |N|/A
/// and τ = T·c/J at both faces of the gear section, the larger governs. Jourawski shear is
/// neglected by hand (zero at the extreme fibre of a single-plane load; ≤ 4V/3A ≈ 4.7 MPa at
/// the neutral axis). Tolerance: 3 % with the default 16 angles (the fibre of maximum
/// stress may fall up to 11.25° from a grid point: cos 11.25° = 0.981), 0.1 % with 720 (the neglected Jourawski shear is ~0.002 % here).
#[test]
fn paper_standstill_case_against_beam_theory() {
    for (angles, tol) in [(16usize, 0.03), (720, 0.001)] {
        let (model, field) = standstill_field(angles);
        let hand = standstill_hand(&model, 126.0);
        let names = ["von Mises", "Tresca", "twin-shear", "UST(b=0.5, α=1)"];
        for s in 0..2 {
            let fe = field.shaft_maxima(s).unwrap();
            let fe_vals = [
                fe.von_mises.value,
                fe.tresca.value,
                fe.twin_shear.value,
                fe.unified.value,
            ];
            println!(
                "angles {angles}, shaft {}: FE max von Mises at element {}, ξ = {}, x = {} m, φ = {:.1}°",
                s + 1,
                fe.von_mises.site.element,
                fe.von_mises.site.station,
                fe.von_mises.site.position,
                fe.von_mises.site.angle.to_degrees()
            );
            for (side, sigma, tau, crit) in hand.faces[s] {
                println!(
                    "  hand, {side} face of the gear: σ = {:.2} MPa, τ = {:.2} MPa, von Mises {:.2}, Tresca {:.2}, twin-shear {:.2}, UST {:.2} MPa",
                    sigma / 1e6,
                    tau / 1e6,
                    crit[0] / 1e6,
                    crit[1] / 1e6,
                    crit[2] / 1e6,
                    crit[3] / 1e6
                );
            }
            for k in 0..4 {
                let (fv, hv) = (fe_vals[k], hand.criteria[s][k]);
                println!(
                    "  {:<16} FE {:8.2} MPa  hand {:8.2} MPa  ({:+.3} %)",
                    names[k],
                    fv / 1e6,
                    hv / 1e6,
                    (fv / hv - 1.0) * 100.0
                );
                assert!(rel(fv, hv) < tol, "shaft {s} {}: {fv} vs {hv}", names[k]);
            }
            // The critical section is the gear node (x = L/2).
            assert!((fe.von_mises.site.position - 0.5).abs() < 1e-12);
        }
        let overall = hand.criteria[0][0].max(hand.criteria[1][0]);
        let fe = field.maxima.von_mises.value;
        println!(
            "angles {angles}: max von Mises over both shafts FE {:.2} MPa, hand {:.2} MPa; safety factor (UST) {:.3}",
            fe / 1e6,
            overall / 1e6,
            field.safety_factor(835e6)
        );
        assert!(rel(fe, overall) < tol);
    }
    // The continuous maxima, with no sampling error: within the neglected Jourawski shear.
    let (model, _) = standstill_field(16);
    let k = &model.stiffness + &model.mean_mesh_stiffness();
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::THETA_X)] = 126.0;
    let m = stress_maxima(&model, &solve(&k, &f), &StressOptions::default()).unwrap();
    let hand = standstill_hand(&model, 126.0);
    for (k, got) in [m.von_mises, m.tresca, m.twin_shear, m.unified]
        .into_iter()
        .enumerate()
    {
        let want = hand.criteria[0][k].max(hand.criteria[1][k]);
        println!(
            "continuous, criterion {k}: {:.4} MPa, hand {:.4} MPa ({:+.2e})",
            got.value / 1e6,
            want / 1e6,
            got.value / want - 1.0
        );
        assert!(
            rel(got.value, want) < 1e-4,
            "criterion {k}: {} vs {want}",
            got.value
        );
    }
}

// ---------------------------------------------------------------------------------------
// Bookkeeping, allocation, validation
// ---------------------------------------------------------------------------------------

fn value_of(p: &StressPoint, k: usize) -> f64 {
    [
        p.criteria.von_mises,
        p.criteria.tresca,
        p.criteria.twin_shear,
        p.criteria.unified,
    ][k]
}

/// The reported maxima equal the maxima over the returned field, their locations name a
/// point with that value, the per-shaft maxima combine to the overall one, and
/// `stress_maxima` returns exactly `stress_field`'s maxima. Reference: direct search
/// over the points; exact equality.
#[test]
fn maxima_and_locations_are_consistent() {
    let (_, field) = standstill_field(16);
    assert_eq!(field.points.len(), 2 * 8 * 3 * 16);
    let m = field.maxima;
    for (k, loc) in [m.von_mises, m.tresca, m.twin_shear, m.unified]
        .into_iter()
        .enumerate()
    {
        let max = field
            .points
            .iter()
            .map(|p| value_of(p, k))
            .fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(loc.value, max);
        let p = field
            .points
            .iter()
            .find(|p| {
                p.site.shaft == loc.site.shaft
                    && p.site.element == loc.site.element
                    && p.site.station == loc.site.station
                    && p.site.angle == loc.site.angle
                    && p.site.radius == loc.site.radius
            })
            .expect("location names an evaluated point");
        assert_eq!(value_of(p, k), max);
        assert_eq!(
            (p.site.node, p.site.position),
            (loc.site.node, loc.site.position)
        );
    }
    let s0 = field.shaft_maxima(0).unwrap();
    let s1 = field.shaft_maxima(1).unwrap();
    assert_eq!(m.unified.value, s0.unified.value.max(s1.unified.value));
    assert!(field.shaft_maxima(2).is_none());
    assert_eq!(field.safety_factor(835e6), 835e6 / m.unified.value);
    // Shaft 2's elements are numbered from 0 and start at global node 10.
    assert!(
        field
            .points
            .iter()
            .filter(|p| p.site.shaft == 1)
            .all(|p| p.site.node == 10 + p.site.element)
    );
}

/// `ShaftStress::maxima` (the continuous maxima) performs no heap allocation once formed
/// (counted by this test binary's global allocator, per thread), and its maxima bracket the
/// sampled field's: at least the largest of 720 sampled angles, at most that over
/// cos(0.25°) (the fibre lies within half a spacing of a sample, and σ and τ there are
/// first-order trigonometric polynomials of φ: the deficit of a sample is ≤ 1 − cos 0.25°
/// ≈ 9.5e-6 of the maximum); the sample nearest the reported location holds the value
/// within that deficit. `stress_maxima` gives the same. Reference: the sampled field (stress tensor and
/// closed-form principal stresses at each point).
#[test]
fn continuous_maxima_bracketed_by_the_sampled_field_without_allocating() {
    let (model, field) = standstill_field(720);
    let k = &model.stiffness + &model.mean_mesh_stiffness();
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::THETA_X)] = 126.0;
    let q = solve(&k, &f);
    let options = StressOptions::default();
    let mut evaluator = ShaftStress::new(&model, &options).unwrap();
    assert_eq!(evaluator.circle_count(), 2 * 8 * 3);
    let before = allocations();
    let m = evaluator.maxima(&q).unwrap();
    let after = allocations();
    assert_eq!(after - before, 0, "ShaftStress::maxima allocated");
    assert_eq!(m, stress_maxima(&model, &q, &options).unwrap());
    let deficit = 1.0 - 0.25f64.to_radians().cos();
    for (k, (c, s)) in [
        (m.von_mises, field.maxima.von_mises),
        (m.tresca, field.maxima.tresca),
        (m.twin_shear, field.maxima.twin_shear),
        (m.unified, field.maxima.unified),
    ]
    .into_iter()
    .enumerate()
    {
        assert!(
            c.value >= s.value && c.value * (1.0 - deficit) <= s.value,
            "criterion {k}: continuous {} against sampled {}",
            c.value,
            s.value
        );
        // The sampled point nearest the reported location holds the value within the deficit.
        let near = field
            .points
            .iter()
            .filter(|p| {
                (p.site.shaft, p.site.element, p.site.station, p.site.radius)
                    == (c.site.shaft, c.site.element, c.site.station, c.site.radius)
            })
            .min_by(|a, b| {
                let off = |p: &&StressPoint| {
                    let d = (p.site.angle - c.site.angle).rem_euclid(std::f64::consts::TAU);
                    d.min(std::f64::consts::TAU - d)
                };
                off(a).total_cmp(&off(b))
            })
            .expect("the reported section was sampled");
        let v = value_of(near, k);
        assert!(
            v <= c.value && v >= c.value * (1.0 - deficit),
            "criterion {k}: {v} at the sample nearest the reported location, maximum {}",
            c.value
        );
    }
    // An unloaded rotor: zero stress, infinite safety factor.
    let zero = evaluator.maxima(&vec![0.0; model.dof_count()]).unwrap();
    assert_eq!(zero.von_mises.value, 0.0);
    assert_eq!(zero.safety_factor(835e6), f64::INFINITY);
}

/// The fatigue safety of the paper's standstill case by hand: at each face of both gear
/// sections, beam theory's bending amplitude σa = |M|·c/I, the Jourawski shear amplitude
/// τa = 4|V|/(3A) (V from the support reactions), the means σm = |N|/A and τm = T·c/J;
/// modified Goodman with von Mises equivalents, n = 1/(√(σa² + 3τa²)/S_e + √(σm² + 3τm²)/S_ut)
/// with the default S_e = 540 MPa and S_ut = 1080 MPa; the lowest over the four faces.
/// Reference: that hand value and its section (the gear node, x = L/2); 1e-4, as the
/// continuous maxima against the same beam theory.
#[test]
fn fatigue_safety_of_the_standstill_case_against_beam_theory() {
    let (model, _) = standstill_field(16);
    let k = &model.stiffness + &model.mean_mesh_stiffness();
    let mut f = vec![0.0; model.dof_count()];
    f[global_dof(1, dof::THETA_X)] = 126.0;
    let q = solve(&k, &f);
    let got = ShaftStress::new(&model, &StressOptions::default())
        .unwrap()
        .fatigue(&q)
        .unwrap();

    let torque = 126.0;
    let mesh = model.mesh.as_ref().unwrap();
    let g = &mesh.geometry;
    let tf = g.tooth_forces(torque);
    let f1 = Vector3::new(tf.axial, -tf.radial, -tf.tangential);
    let m1 = Vector3::new(0.0, g.working_pitch_radius[0], 0.0).cross(&f1);
    let m2 = Vector3::new(0.0, -g.working_pitch_radius[1], 0.0).cross(&-f1);
    let torque2 = torque * g.base_radius[1] / g.base_radius[0];
    let spec = &model.spec;
    let gp = spec.gear_pair.as_ref().unwrap();
    let c = 0.015;
    let (area, i) = (PI * c * c, PI / 4.0 * c.powi(4));
    let (se, sut) = (540e6, 1080e6);
    let mut hand = f64::INFINITY;
    for (s, (node, f, m)) in [(gp.gear1_node, f1, m1), (gp.gear2_node, -f1, m2)]
        .into_iter()
        .enumerate()
    {
        let first = *spec.shaft_nodes(s).start();
        let els = &spec.shafts[s].elements;
        let a: f64 = els[..node - first].iter().map(|e| e.length).sum();
        let l: f64 = els.iter().map(|e| e.length).sum();
        let [left, right] = simply_supported(l, a, f, m);
        // The left support's reaction is the shear left of the gear; right of it, with F.
        let r0 = [-(f.y * (l - a) - m.z) / l, -(f.z * (l - a) + m.y) / l];
        let v_left = r0[0].hypot(r0[1]);
        let v_right = (r0[0] + f.y).hypot(r0[1] + f.z);
        let (t_left, t_right) = if s == 0 {
            (torque, 0.0)
        } else {
            (0.0, torque2)
        };
        for (mb, v, n, t) in [
            (left, v_left, tf.axial, t_left),
            (right, v_right, 0.0, t_right),
        ] {
            let sa = mb[0].hypot(mb[1]) * c / i;
            let ta = 4.0 * v / (3.0 * area);
            let (sm, tm) = (n.abs() / area, t * c / (2.0 * i));
            let amplitude = (sa * sa + 3.0 * ta * ta).sqrt();
            let mean = (sm * sm + 3.0 * tm * tm).sqrt();
            hand = hand.min(1.0 / (amplitude / se + mean / sut));
        }
    }
    println!(
        "fatigue safety: FE {:.5} (σa′ {:.2} MPa, σm′ {:.2} MPa) at x = {} m, hand {hand:.5}",
        got.state.safety,
        got.state.amplitude / 1e6,
        got.state.mean / 1e6,
        got.site.position
    );
    assert!(
        rel(got.state.safety, hand) < 1e-4,
        "{} vs {hand}",
        got.state.safety
    );
    assert!(
        (got.site.position - 0.5).abs() < 1e-12,
        "at x = {}",
        got.site.position
    );
    // An unloaded rotor has an infinite fatigue safety.
    let zero = ShaftStress::new(&model, &StressOptions::default())
        .unwrap()
        .fatigue(&vec![0.0; model.dof_count()])
        .unwrap();
    assert_eq!(zero.state.safety, f64::INFINITY);
}

/// Invalid options and a wrong-length displacement vector are refused with a typed error
/// naming the field and the value. Reference: the documented admissible ranges.
#[test]
fn options_are_validated() {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let q = vec![0.0; model.dof_count()];
    let base = StressOptions::default();
    assert_eq!(base.stations, vec![0.0, 0.5, 1.0]);
    assert_eq!(base.angles, 16);
    assert_eq!(base.ust, UstParams { b: 0.5, alpha: 1.0 });
    assert!(base.validate().is_ok());
    let cases: Vec<(StressOptions, &str, f64)> = vec![
        (
            StressOptions {
                stations: vec![],
                ..base.clone()
            },
            "stations",
            0.0,
        ),
        (
            StressOptions {
                stations: vec![0.0, 1.5],
                ..base.clone()
            },
            "stations[1]",
            1.5,
        ),
        (
            StressOptions {
                stations: vec![-0.1],
                ..base.clone()
            },
            "stations[0]",
            -0.1,
        ),
        (
            StressOptions {
                stations: vec![0.5, 0.5, f64::NAN],
                ..base.clone()
            },
            "stations[2]",
            f64::NAN,
        ),
        (
            StressOptions {
                angles: 0,
                ..base.clone()
            },
            "angles",
            0.0,
        ),
        (
            StressOptions {
                ust: UstParams { b: 1.2, alpha: 1.0 },
                ..base.clone()
            },
            "ust.b",
            1.2,
        ),
        (
            StressOptions {
                ust: UstParams { b: 0.5, alpha: 0.0 },
                ..base.clone()
            },
            "ust.alpha",
            0.0,
        ),
    ];
    for (options, field, value) in cases {
        for err in [
            options.validate().unwrap_err(),
            stress_field(&model, &q, &options).unwrap_err(),
            stress_maxima(&model, &q, &options).unwrap_err(),
        ] {
            let StressError::InvalidOption {
                field: f, value: v, ..
            } = &err
            else {
                panic!("unexpected {err:?}");
            };
            assert_eq!(f, field);
            assert!(
                *v == value || (v.is_nan() && value.is_nan()),
                "{v} vs {value}"
            );
            assert!(err.to_string().contains(field), "{err}");
        }
    }
    let err = stress_maxima(&model, &q[1..], &base).unwrap_err();
    assert_eq!(
        err,
        StressError::DofMismatch {
            expected: model.dof_count(),
            got: model.dof_count() - 1
        }
    );
}
