//! Static analysis (`src/analysis/statics.rs`) and the undamped critical speed map
//! (`src/analysis/critical_map.rs`), each against an independent reference: the
//! simulation's own start, conservation (equilibrium of each shaft), the strain recovery
//! of `strength/shaft.rs`, the simply supported Timoshenko beam, the beam-theory hand
//! values of the paper's standstill case (`tests/physics/shaft_stress.rs`, `standstill_hand`), the
//! bisected 1X crossings of `modal::critical_speeds`, the pinned–pinned rotating
//! Timoshenko shaft and the rigid shaft on soft springs.

use std::f64::consts::PI;

use helical_gear_rotor::analysis::critical_map::{
    SyncCritical, critical_speed_map, synchronous_critical_speeds, with_isotropic_bearings,
};
use helical_gear_rotor::analysis::modal::{ModeKind, Whirl, critical_speeds};
use helical_gear_rotor::analysis::statics::{
    NodalForce, StaticAnalysis, StaticLoads, Support, static_analysis,
};
use helical_gear_rotor::spec::{
    AxialStopSpec, BearingSpec, DriveSpec, Material, RotorSpec, ShaftSpec,
};
use helical_gear_rotor::strength::shaft::{element_displacements, section_resultants};
use helical_gear_rotor::{RotorModel, Simulation, SimulationOptions};
use nalgebra::Vector3;

const TORQUE: f64 = 126.0;

fn paper() -> (RotorModel, StaticAnalysis) {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let loads = StaticLoads {
        torque: TORQUE,
        nodal: vec![],
    };
    let st = static_analysis(&model, &loads).unwrap();
    (model, st)
}

/// A uniform single shaft of `n` elements on bearings at both ends (isotropic k_b, no
/// rotational stiffness: pinned), an axial stop at node 1 and a torsional bearing term at
/// node 1 so that K is positive definite; no disks, no mesh.
fn single_shaft(length: f64, radius: f64, n: usize, k_b: f64) -> RotorSpec {
    let bearing = |node, ktt| BearingSpec {
        node,
        kyy: k_b,
        kzz: k_b,
        ktt,
        ..BearingSpec::default()
    };
    RotorSpec {
        shafts: vec![ShaftSpec::uniform(
            Material::paper_steel(),
            length,
            radius,
            n,
        )],
        disks: vec![],
        bearings: vec![bearing(1, 1e5), bearing(n + 1, 0.0)],
        axial_stops: vec![AxialStopSpec {
            node: 1,
            stiffness: 1e9,
            damping: 0.0,
        }],
        load_coupling: None,
        drive_node: 1,
        gear_pair: None,
        unbalances: vec![],
        drive: DriveSpec::default(),
    }
}

// ---------------------------------------------------------------------------------------
// Static analysis
// ---------------------------------------------------------------------------------------

/// Reference: the simulation's start. `Simulation::static_solution` (the start of the
/// default dynamometer mode) and the static analysis are the same solve: bit for bit.
#[test]
fn the_static_solution_is_the_simulations_start() {
    let (_, st) = paper();
    let mut spec = RotorSpec::paper();
    spec.unbalances.clear();
    let sim = Simulation::new(&spec, SimulationOptions::default(), TORQUE, 0.0).unwrap();
    assert_eq!(sim.static_solution(TORQUE).unwrap(), st.q);
}

/// Conservation: each shaft is a free body loaded by its support reactions, the tooth
/// force on its gear and the applied loads (the drive torque). Σ F = 0 and Σ (M + r × F) = 0
/// about the shaft's first node, all three axes, to the solve's round-off (relative to the
/// largest force and to the largest force × shaft length).
#[test]
fn each_shaft_is_in_equilibrium() {
    let (model, st) = paper();
    let spec = &model.spec;
    for s in 0..2 {
        let nodes = spec.shaft_nodes(s);
        let x_of = |node: usize| st.nodes.iter().find(|n| n.node == node).unwrap().x;
        let loads = st
            .reactions
            .iter()
            .map(|r| (r.node, r.force))
            .chain(st.tooth_forces.iter().map(|t| (t.node, t.force)))
            .chain(st.applied.iter().map(|a| (a.node, a.load)))
            .filter(|(node, _)| nodes.contains(node));
        let (mut f, mut m, mut scale) = (Vector3::zeros(), Vector3::zeros(), 0.0_f64);
        for (node, g) in loads {
            let force = Vector3::new(g[0], g[1], g[2]);
            let r = Vector3::new(x_of(node), 0.0, 0.0);
            f += force;
            m += Vector3::new(g[3], g[4], g[5]) + r.cross(&force);
            scale = scale.max(force.norm());
        }
        let length = x_of(*nodes.end());
        println!(
            "shaft {}: ΣF = {:.3e} N, ΣM = {:.3e} N·m (largest force {scale:.1} N)",
            s + 1,
            f.norm(),
            m.norm()
        );
        assert!(f.norm() < 1e-9 * scale, "shaft {s}: ΣF = {f}");
        assert!(m.norm() < 1e-9 * scale * length, "shaft {s}: ΣM = {m}");
    }
}

/// Reference: the strain recovery of `strength::shaft::section_resultants` (N = EA u′,
/// V = κGA γ, T = GJ θx′, M = EI θ′ from the shape functions). The end forces K_e q_e and
/// the strains agree because the interdependent interpolation holds the exact static
/// field of a loaded-at-the-ends Timoshenko beam; 1e-9 of the largest resultant.
#[test]
fn end_forces_equal_the_strain_recovery() {
    let (model, st) = paper();
    let scale = |f: fn(&helical_gear_rotor::strength::section::Resultants) -> f64| {
        st.ends
            .iter()
            .map(|e| f(&e.resultants).abs())
            .fold(0.0, f64::max)
    };
    let (fs, ms) = (
        scale(|r| r.n.abs().max(r.vy.abs()).max(r.vz.abs())),
        scale(|r| r.t.abs().max(r.my.abs()).max(r.mz.abs())),
    );
    for e in &st.ends {
        let first = if e.station == 0.0 { e.node } else { e.node - 1 };
        let placed = model.elements.iter().find(|p| p.node == first).unwrap();
        let r = section_resultants(
            &placed.element,
            e.station,
            &element_displacements(&st.q, first),
        );
        let a = e.resultants;
        for (got, want, sc) in [
            (a.n, r.n, fs),
            (a.vy, r.vy, fs),
            (a.vz, r.vz, fs),
            (a.t, r.t, ms),
            (a.my, r.my, ms),
            (a.mz, r.mz, ms),
        ] {
            assert!(
                (got - want).abs() < 1e-9 * sc,
                "node {} ξ {}: {got} vs {want}",
                e.node,
                e.station
            );
        }
    }
}

/// Closed form: a simply supported uniform shaft (L = 1 m, r = 20 mm, 10 elements, paper
/// steel; bearings of 1e12 N/m at both ends, no rotational stiffness) with a point load
/// P = (0, Py, Pz) at mid-span. Statics: reactions −P/2 at each end, V = +P/2 left of the
/// load and −P/2 right of it, Mz(x) = −Py·x/2 and My(x) = +Pz·x/2 left of it (mirror right;
/// |M|max = PL/4 at mid-span, linear in between). Mid-span deflection
/// w = PL³/(48EI) + PL/(4κGA) + P/(2k_b): bending, Timoshenko shear (κ of Cowper as in
/// `cross_section.rs`) and the chord's rigid translation on the bearings (the bearings'
/// share is 3e-7 of the total here; it is part of the reference, not of the tolerance). The
/// element is exact for nodal loads: 1e-9.
#[test]
fn simply_supported_shaft_with_a_point_load() {
    let (l, r, n, k_b) = (1.0, 0.02, 10, 1e12);
    let spec = single_shaft(l, r, n, k_b);
    let model = RotorModel::new(&spec).unwrap();
    let (py, pz) = (1000.0, -400.0);
    let loads = StaticLoads {
        torque: 0.0,
        nodal: vec![NodalForce {
            node: n / 2 + 1,
            load: [0.0, py, pz, 0.0, 0.0, 0.0],
        }],
    };
    let st = static_analysis(&model, &loads).unwrap();
    let el = &model.elements[0].element;
    let (a, i) = (el.section.area(), el.section.second_moment());
    let mid = st.nodes.iter().find(|s| s.node == n / 2 + 1).unwrap();
    let mut worst: f64 = 0.0;
    for (p, w) in [(py, mid.q[1]), (pz, mid.q[2])] {
        let bending = p * l.powi(3) / (48.0 * el.e * i);
        let shear = p * l / (4.0 * el.kappa * el.g * a);
        let want = bending + shear + p / (2.0 * k_b);
        println!(
            "mid-span {w:.9e} m vs {want:.9e} m (bending {bending:.4e}, shear {shear:.4e}): {:+.1e}",
            w / want - 1.0
        );
        worst = worst.max((w / want - 1.0).abs());
        assert!((w - want).abs() < 1e-9 * want.abs());
    }
    let pmax = py.abs().max(pz.abs());
    for e in &st.ends {
        let left = e.x < 0.5 * l || (e.x == 0.5 * l && e.station == 1.0);
        let (sv, arm) = if left { (0.5, e.x) } else { (-0.5, l - e.x) };
        let res = e.resultants;
        let want = [
            (res.vy, sv * py, pmax),
            (res.vz, sv * pz, pmax),
            (res.mz, -0.5 * py * arm, pmax * l / 4.0),
            (res.my, 0.5 * pz * arm, pmax * l / 4.0),
            (res.n, 0.0, pmax),
            (res.t, 0.0, pmax * l),
        ];
        for (got, w, sc) in want {
            worst = worst.max((got - w).abs() / sc);
            assert!((got - w).abs() < 1e-9 * sc, "x = {}: {got} vs {w}", e.x);
        }
    }
    let peak = st.largest_bending_moment().unwrap();
    assert!((peak.x - 0.5 * l).abs() < 1e-12);
    let m = peak.resultants.my.hypot(peak.resultants.mz);
    let want = py.hypot(pz) * l / 4.0;
    assert!((m - want).abs() < 1e-9 * want, "M_max {m} vs PL/4 {want}");
    for b in st
        .reactions
        .iter()
        .filter(|r| matches!(r.support, Support::Bearing(_)))
    {
        for (got, w) in [(b.force[1], -py / 2.0), (b.force[2], -pz / 2.0)] {
            assert!((got - w).abs() < 1e-9 * pmax, "reaction {got} vs {w}");
        }
    }
    println!("simply supported: worst relative deviation {worst:.1e}");
}

/// Beam theory, the reasoning of `standstill_hand` in `tests/physics/shaft_stress.rs`: the tooth
/// forces Ft, Fr, Fa of `GearGeometry::tooth_forces(126 N·m)` at the pitch point of each
/// gear (centre line along +y: on gear 1 F1 = (Fa, −Fr, −Ft) at (0, r_w1, 0), moment
/// M1 = r × F1, so M1x = −T; on gear 2 F2 = −F1 at (0, −r_w2, 0)); each shaft has two
/// lateral supports and is statically determinate, so the bearing reactions follow from
/// the statics of a simply supported shaft whatever the bearing stiffness: at x = L,
/// R_Ly = −(a Fy + Mz)/L, R_Lz = (My − a Fz)/L, at x = 0 R_0 = −F − R_L (lateral). The axial
/// stop carries −Fx, the load coupling −M2x (shaft 2); shaft 1's torsion is held by the
/// mesh alone. Round-off: 1e-9 of the largest reaction.
#[test]
fn paper_reactions_against_beam_theory() {
    let (model, st) = paper();
    let spec = &model.spec;
    let g = &model.mesh.as_ref().unwrap().geometry;
    let tf = g.tooth_forces(TORQUE);
    let rw = g.working_pitch_radius;
    let f1 = Vector3::new(tf.axial, -tf.radial, -tf.tangential);
    let m1 = Vector3::new(0.0, rw[0], 0.0).cross(&f1);
    let f2 = -f1;
    let m2 = Vector3::new(0.0, -rw[1], 0.0).cross(&f2);
    let gp = spec.gear_pair.as_ref().unwrap();
    let mut hand: Vec<(usize, [f64; 6])> = Vec::new();
    for (s, node, f, m) in [(0, gp.gear1_node, f1, m1), (1, gp.gear2_node, f2, m2)] {
        let first = *spec.shaft_nodes(s).start();
        let last = *spec.shaft_nodes(s).end();
        let els = &spec.shafts[s].elements;
        let a: f64 = els[..node - first].iter().map(|e| e.length).sum();
        let l: f64 = els.iter().map(|e| e.length).sum();
        let rl = [-(a * f.y + m.z) / l, (m.y - a * f.z) / l];
        let r0 = [-f.y - rl[0], -f.z - rl[1]];
        hand.push((first, [0.0, r0[0], r0[1], 0.0, 0.0, 0.0]));
        hand.push((last, [0.0, rl[0], rl[1], 0.0, 0.0, 0.0]));
        hand.push((first, [-f.x, 0.0, 0.0, 0.0, 0.0, 0.0]));
        if s == 1 {
            hand.push((last, [0.0, 0.0, 0.0, -m.x, 0.0, 0.0]));
        }
    }
    // Order of `reactions`: bearings (nodes 1, 9, 10, 18), stops (1, 10), load coupling.
    let order = [0usize, 1, 3, 4, 2, 5, 6];
    let scale = hand
        .iter()
        .flat_map(|h| h.1)
        .fold(0.0_f64, |a, v| a.max(v.abs()));
    assert_eq!(st.reactions.len(), 7);
    for (r, &k) in st.reactions.iter().zip(&order) {
        let (node, want) = hand[k];
        assert_eq!(r.node, node);
        println!(
            "{:?} at node {node}: FE {:?}\n{:>28} hand {want:?}",
            r.support, r.force, ""
        );
        for (got, w) in r.force.iter().zip(want) {
            assert!(
                (got - w).abs() < 1e-9 * scale,
                "{:?}: {got} vs {w}",
                r.support
            );
        }
    }
    let peak = st.largest_bending_moment().unwrap();
    println!(
        "largest bending moment {:.3} N·m at shaft {}, node {}, x = {} m",
        peak.resultants.my.hypot(peak.resultants.mz),
        peak.shaft + 1,
        peak.node,
        peak.x
    );
}

// ---------------------------------------------------------------------------------------
// Undamped critical speed map
// ---------------------------------------------------------------------------------------

/// Reference: `modal::critical_speeds`, which sweeps the speed, follows each sorted
/// frequency curve of the gyroscopic eigenproblem and bisects its crossing with the 1X line
/// to 1e-6. Every crossing it finds in 500–9,000 rpm is one of the synchronous critical
/// speeds of K φ = ω²(M − iG) φ, with the same whirl, to 2e-6 (its bisection tolerance).
#[test]
fn synchronous_speeds_equal_the_bisected_crossings() {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let km = model.mean_mesh_stiffness();
    let ours = synchronous_critical_speeds(&model, Some(km.as_ref())).unwrap();
    let bisected =
        critical_speeds(&model, Some(km.as_ref()), (500.0, 9000.0), 1.0, 16, 18).unwrap();
    assert!(bisected.len() >= 4, "{bisected:?}");
    for c in &bisected {
        let near = ours
            .iter()
            .min_by(|a, b| {
                (a.speed_rpm - c.speed_rpm)
                    .abs()
                    .total_cmp(&(b.speed_rpm - c.speed_rpm).abs())
            })
            .unwrap();
        println!(
            "bisected {:.2} rpm {:?} {:?}; eigen {:.2} rpm {:?} {:?}",
            c.speed_rpm, c.kind, c.whirl, near.speed_rpm, near.kind, near.whirl
        );
        assert!((near.speed_rpm / c.speed_rpm - 1.0).abs() < 2e-6);
        assert_eq!((near.kind, near.whirl), (c.kind, c.whirl));
    }
}

/// Exact pinned–pinned rotating Timoshenko shaft in synchronous whirl, mode n, k = nπ/L:
///   (κGAk² − ρAω²)(EIk² + κGA − ρI_e ω²) = (κGAk)²,
/// the rotary inertia ρI replaced by ρI_e = ρI − s ρJ (J = 2I; s = +1 forward, −1 backward:
/// the gyroscopic moment ρJΩω at Ω = ω). The smaller root ω² [rad²/s²].
fn pinned_pinned(spec: &RotorSpec, n: usize, forward: bool) -> f64 {
    let m = RotorModel::new(spec).unwrap();
    let el = &m.elements[0].element;
    let l: f64 = spec.shafts[0].elements.iter().map(|e| e.length).sum();
    let (a, i) = (el.section.area(), el.section.second_moment());
    let k = n as f64 * PI / l;
    let kga = el.kappa * el.g * a;
    let ri = el.rho * i * if forward { -1.0 } else { 3.0 };
    let ra = el.rho * a;
    // ra·ri ω⁴ − [ra(EIk² + κGA) + κGAk²·ri] ω² + κGA·EI k⁴ = 0.
    let (qa, qb, qc) = (
        ra * ri,
        ra * (el.e * i * k * k + kga) + kga * k * k * ri,
        kga * el.e * i * k.powi(4),
    );
    // The root that tends to EIk⁴/ρA; written without cancellation.
    2.0 * qc / (qb + (qb * qb - 4.0 * qa * qc).sqrt())
}

/// Rigid-bearing limit. A uniform slender shaft, L = 1 m, r = 5 mm (L/r = 200), no disks,
/// on isotropic bearings of k_b = 1e13 N/m, with 50 and 100 elements. Reference: the
/// pinned–pinned rotating Timoshenko shaft above (Euler–Bernoulli ω_n = (nπ/L)²√(EI/ρA)
/// differs from it by 2e-4 (n = 1) to 2e-3 (n = 3) here, shear, rotary inertia and
/// gyroscopics, so they are in the reference). The leading error is the discretization: of
/// the rotary-inertia and shear terms, ≈ 0.03 (kh)²(kr)² (second order; measured on a
/// stubby r = 20 mm shaft), and of the bending part, O((kh)⁴), h the element length; the
/// test checks that it falls more than 4-fold from 50 to 100 elements (n = 2, 3; measured
/// 5.0) and that at 100 elements it is below 1e-6 up to n = 3 (measured 6.6e-7 at n = 3),
/// the tolerance. The bearing
/// compliance, δω/ω ≈ −(48EI/L³)/(2k_b) ≈ −3e-10, is below it.
#[test]
fn rigid_bearings_give_the_pinned_pinned_shaft() {
    let k_b = 1e13;
    let runs: Vec<(RotorSpec, Vec<SyncCritical>)> = [50, 100]
        .iter()
        .map(|&n| {
            let spec = single_shaft(1.0, 0.005, n, k_b);
            let speeds = critical_speed_map(&spec, &[k_b], 6).unwrap()[0]
                .speeds
                .clone();
            (spec, speeds)
        })
        .collect();
    let m = RotorModel::new(&runs[0].0).unwrap();
    let el = &m.elements[0].element;
    let (a, i) = (el.section.area(), el.section.second_moment());
    let mut worst: f64 = 0.0;
    for n in 1..=3 {
        for (j, forward) in [(2 * n - 2, false), (2 * n - 1, true)] {
            let want = pinned_pinned(&runs[0].0, n, forward).sqrt() * 30.0 / PI;
            let eb = (n as f64 * PI).powi(2) * (el.e * i / (el.rho * a)).sqrt() * 30.0 / PI;
            let whirl = if forward {
                Whirl::Forward
            } else {
                Whirl::Backward
            };
            let dev: Vec<f64> = runs
                .iter()
                .map(|(_, got)| {
                    assert_eq!(got[j].whirl, Some(whirl));
                    got[j].speed_rpm / want - 1.0
                })
                .collect();
            println!(
                "n = {n} {whirl:?}: closed form {want:.4} rpm; 50 el. {:+.2e}, 100 el. {:+.2e} (ratio {:.1}); Euler–Bernoulli {eb:.4} rpm ({:+.2e})",
                dev[0],
                dev[1],
                dev[0] / dev[1],
                want / eb - 1.0
            );
            if n >= 2 {
                assert!(dev[0] / dev[1] > 4.0, "{dev:?}");
            }
            worst = worst.max(dev[1].abs());
        }
    }
    println!("rigid bearings: worst deviation at 100 elements {worst:.1e}");
    assert!(worst < 1e-6);
}

/// Soft-bearing limit. The same shaft with 10 elements on k_b = 10 and 100 N/m. Reference:
/// the rigid shaft on springs: bounce ω² = 2k_b/m (both whirls), pitch about the centre
/// ω² = 2k_b(L/2)²/(I_t ∓ I_p), forward (−) and backward (+), with I_t = mL²/12 + ρIL
/// (the elements' rotary inertia, which the consistent mass includes: a rigid tilt has
/// θ = const) and I_p = ρJL (the elements' gyroscopic term). Next-order term: the shaft's
/// flexibility, δω/ω = O(k_b/k_shaft) with k_shaft ~ 48EI/L³ = 1.3e6 N/m; the test checks
/// that the deviation shrinks tenfold from 100 to 10 N/m and is below 1e-5 at 10 N/m.
#[test]
fn soft_bearings_give_the_rigid_shaft_on_springs() {
    let (l, r) = (1.0, 0.02);
    let mut dev = Vec::new();
    for k_b in [100.0, 10.0] {
        let spec = single_shaft(l, r, 10, k_b);
        let got = critical_speed_map(&spec, &[k_b], 4).unwrap()[0]
            .speeds
            .clone();
        let m = RotorModel::new(&spec).unwrap();
        let el = &m.elements[0].element;
        let (a, i) = (el.section.area(), el.section.second_moment());
        let mass = el.rho * a * l;
        let it = mass * l * l / 12.0 + el.rho * i * l;
        let ip = el.rho * 2.0 * i * l;
        let kp = 2.0 * k_b * (l / 2.0).powi(2);
        let rpm = |w2: f64| w2.sqrt() * 30.0 / PI;
        let want = [
            (rpm(2.0 * k_b / mass), None),
            (rpm(2.0 * k_b / mass), None),
            (rpm(kp / (it + ip)), Some(Whirl::Backward)),
            (rpm(kp / (it - ip)), Some(Whirl::Forward)),
        ];
        let mut worst: f64 = 0.0;
        for (c, (w, whirl)) in got.iter().zip(want) {
            println!(
                "k_b = {k_b}: {:.6} rpm {:?}, rigid shaft {w:.6} rpm ({:+.2e})",
                c.speed_rpm,
                c.whirl,
                c.speed_rpm / w - 1.0
            );
            if whirl.is_some() {
                assert_eq!(c.whirl, whirl);
            }
            worst = worst.max((c.speed_rpm / w - 1.0).abs());
        }
        dev.push(worst);
    }
    println!(
        "soft bearings: worst deviation {:.2e} at 100 N/m, {:.2e} at 10 N/m",
        dev[0], dev[1]
    );
    assert!(dev[1] < 1e-5);
    assert!(dev[0] / dev[1] > 8.0 && dev[0] / dev[1] < 12.0);
}

/// The map sets every bearing isotropic, without cross terms or damping, and keeps the
/// rest of the specification; its speeds are lateral and ascending.
#[test]
fn the_map_is_isotropic_lateral_and_ascending() {
    let spec = RotorSpec::paper();
    let iso = with_isotropic_bearings(&spec, 3e7);
    for b in &iso.bearings {
        assert_eq!(
            (b.kyy, b.kzz, b.kyz, b.kzy, b.cyy, b.czz),
            (3e7, 3e7, 0.0, 0.0, 0.0, 0.0)
        );
    }
    assert_eq!(iso.disks, spec.disks);
    let map = critical_speed_map(&spec, &[1e6, 1e9], 6).unwrap();
    for p in &map {
        assert_eq!(p.speeds.len(), 6);
        assert!(p.speeds.iter().all(|c| c.kind == ModeKind::Lateral));
        assert!(
            p.speeds
                .windows(2)
                .all(|w| w[0].speed_rpm <= w[1].speed_rpm)
        );
    }
    assert!(map[0].speeds[0].speed_rpm < map[1].speeds[0].speed_rpm);
}
