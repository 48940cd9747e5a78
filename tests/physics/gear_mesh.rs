//! Gear mesh coupling v·vᵀ: structure (symmetric, PSD, rank 1), rigid-body kinematics of
//! the pair, static tooth forces against the textbook force relations (ISO 21771 / any
//! machine-design text: F_t = T/r_w1, F_r = F_t tan α_wt, F_a = F_t tan β,
//! F_n = T/(r_b1 cos βb)), the flank-normal ⟂ tooth-trace property, global equilibrium, and
//! the coupled modal analysis of the paper's case.

use std::f64::consts::PI;

use helical_gear_rotor::analysis::modal::{rotor_modes_at_speed, undamped_modes};
use helical_gear_rotor::gear::mesh::GearMesh;
use helical_gear_rotor::spec::gear_geometry::Hand;
use helical_gear_rotor::{RotorModel, RotorSpec};
use nalgebra::{SMatrix, SVector, Vector3};

fn paper_mesh(hand1: Hand, drive: f64, psi: f64) -> GearMesh {
    let mut spec = RotorSpec::paper();
    let g = spec.gear_pair.as_mut().unwrap();
    g.gears.hand1 = hand1;
    g.drive_direction = drive;
    g.centre_line_angle = psi;
    GearMesh::new(&spec).unwrap().unwrap()
}

fn all_cases() -> Vec<(Hand, f64, f64)> {
    let mut v = Vec::new();
    for hand in [Hand::Right, Hand::Left] {
        for drive in [1.0, -1.0] {
            for psi in [0.0, 0.7, -2.0] {
                v.push((hand, drive, psi));
            }
        }
    }
    v
}

#[test]
fn mesh_matrix_is_symmetric_psd_rank_one() {
    for (hand, drive, psi) in all_cases() {
        let mesh = paper_mesh(hand, drive, psi);
        let k: SMatrix<f64, 12, 12> = mesh.v * mesh.v.transpose() * mesh.mean_normal_stiffness();
        assert_eq!(k, k.transpose());
        let eig = k.symmetric_eigen().eigenvalues;
        let max = eig.max();
        assert!(eig.min() > -1e-12 * max, "not PSD: {eig}");
        assert_eq!(
            eig.iter().filter(|e| e.abs() > 1e-12 * max).count(),
            1,
            "rank 1"
        );
        assert!((mesh.normal.norm() - 1.0).abs() < 1e-15);
    }
}

#[test]
fn rigid_motions_of_the_pair_do_not_deflect_the_mesh() {
    for (hand, drive, psi) in all_cases() {
        let mesh = paper_mesh(hand, drive, psi);
        let a = mesh.geometry.centre_distance;
        let o2 = Vector3::new(0.0, a * psi.cos(), a * psi.sin());
        // Rigid body: translation u and small rotation w about gear 1's centre; gear 2's
        // centre then moves by u + w × o2.
        for (u, w) in [
            (Vector3::new(1.0, 0.0, 0.0), Vector3::zeros()),
            (Vector3::new(0.0, 1.0, 0.0), Vector3::zeros()),
            (Vector3::new(0.0, 0.0, 1.0), Vector3::zeros()),
            (Vector3::zeros(), Vector3::new(1.0, 0.0, 0.0)),
            (Vector3::zeros(), Vector3::new(0.0, 1.0, 0.0)),
            (Vector3::zeros(), Vector3::new(0.0, 0.0, 1.0)),
        ] {
            let u2 = u + w.cross(&o2);
            let q = SVector::<f64, 12>::from_iterator(
                u.iter()
                    .chain(w.iter())
                    .chain(u2.iter())
                    .chain(w.iter())
                    .copied(),
            );
            assert!(
                mesh.v.dot(&q).abs() < 1e-14,
                "rigid motion deflects: {}",
                mesh.v.dot(&q)
            );
        }
        // Kinematic gear rotation θ2 = −θ1·r_b1/r_b2.
        let rb = mesh.geometry.base_radius;
        let mut q = SVector::<f64, 12>::zeros();
        q[3] = 1e-3;
        q[9] = -1e-3 * rb[0] / rb[1];
        assert!(mesh.v.dot(&q).abs() < 1e-17, "{}", mesh.v.dot(&q));
    }
}

#[test]
fn static_torque_gives_the_textbook_tooth_forces() {
    let torque = 126.0;
    for (hand, drive, psi) in all_cases() {
        let mesh = paper_mesh(hand, drive, psi);
        let g = &mesh.geometry;
        let kn = mesh.mean_normal_stiffness();
        // Gear 2 held; gear 1 free in torsion only, loaded by T = drive·126 N·m:
        // k_n v_θ² θ = T, force along n on gear 2: F_n = k_n v_θ θ.
        let t = drive * torque;
        let v_theta = mesh.v[3];
        let theta = t / (kn * v_theta * v_theta);
        let fn_ = kn * v_theta * theta;
        let rb1 = g.base_radius[0];
        let cbb = g.base_helix_angle.cos();
        assert!((fn_ - torque / (rb1 * cbb)).abs() < 1e-9 * fn_, "F_n {fn_}");
        // Force on gear 1 (−F_n n) resolved at the pitch point in gear 1's frame.
        let f1 = -mesh.normal * fn_;
        let e_r = Vector3::new(0.0, psi.cos(), psi.sin()); // from gear 1 towards gear 2
        let e_t = Vector3::new(0.0, -psi.sin(), psi.cos()); // +x rotation direction at P
        let ft = torque / g.working_pitch_radius[0];
        assert!(
            (f1.dot(&e_t) + drive * ft).abs() < 1e-9 * ft,
            "tangential opposes the drive"
        );
        assert!(
            (f1.dot(&e_r) + ft * g.working_pressure_angle.tan()).abs() < 1e-9 * ft,
            "radial separates"
        );
        // Axial: the flank normal is perpendicular to the tooth trace of gear 1 at P
        // (right-hand helix x = pθ: trace (cos β, h sin β·e_t)).
        let h = if hand == Hand::Right { 1.0 } else { -1.0 };
        let beta = g.params.helix_angle;
        let trace = Vector3::new(beta.cos(), 0.0, 0.0) + e_t * (h * beta.sin());
        assert!(
            f1.dot(&trace).abs() < 1e-9 * ft,
            "normal force not ⟂ tooth trace"
        );
        assert!(
            (f1.x - h * drive * ft * beta.tan()).abs() < 1e-9 * ft,
            "axial {}",
            f1.x
        );
        // Moment of the tooth force about gear 1's axis balances the drive torque.
        let p1 = e_r * g.working_pitch_radius[0];
        assert!((p1.cross(&f1).x + t).abs() < 1e-9 * torque);
        // Gear 2 receives T·r_b2/r_b1 in its own rotation sense (opposite to gear 1).
        let p2 = -e_r * g.working_pitch_radius[1];
        let m2 = p2.cross(&(-f1)).x;
        assert!((m2 + t * g.base_radius[1] / rb1).abs() < 1e-9 * torque * 3.6);
    }
}

#[test]
fn the_pair_is_in_equilibrium_under_any_deflection() {
    // Generalized mesh forces f = −k v (v·q) sum to zero force and zero moment about the
    // origin (gear 2 centre at o2) for arbitrary q.
    let mesh = paper_mesh(Hand::Right, 1.0, 0.3);
    let a = mesh.geometry.centre_distance;
    let o2 = Vector3::new(0.0, a * 0.3f64.cos(), a * 0.3f64.sin());
    let q = SVector::<f64, 12>::from_fn(|i, _| ((i * 7 + 3) as f64).sin() * 1e-5);
    let f = -mesh.v * mesh.v.dot(&q) * mesh.mean_normal_stiffness();
    let f1 = f.fixed_rows::<3>(0).into_owned();
    let m1 = f.fixed_rows::<3>(3).into_owned();
    let f2 = f.fixed_rows::<3>(6).into_owned();
    let m2 = f.fixed_rows::<3>(9).into_owned();
    let scale = f.norm();
    assert!((f1 + f2).norm() < 1e-12 * scale);
    assert!((m1 + m2 + o2.cross(&f2)).norm() < 1e-12 * scale);
}

#[test]
fn coupled_paper_case_has_no_rigid_modes_unless_torsion_is_free() {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let k = &model.stiffness + model.mean_mesh_stiffness();
    let modes = undamped_modes(model.mass.as_ref(), k.as_ref()).unwrap();
    assert_eq!(
        modes.rigid, 0,
        "supports, stops and the load coupling fix every rigid motion"
    );
    // Without the load coupling the geared pair can turn as a rigid body: exactly one mode,
    // and it is the kinematic rotation θ2 = −θ1·r_b1/r_b2.
    let mut spec = RotorSpec::paper();
    spec.load_coupling = None;
    let free = RotorModel::new(&spec).unwrap();
    let k = &free.stiffness + free.mean_mesh_stiffness();
    let modes = undamped_modes(free.mass.as_ref(), k.as_ref()).unwrap();
    assert_eq!(modes.rigid, 1);
    let rb = free.mesh.as_ref().unwrap().geometry.base_radius;
    let t1 = modes.shapes[(6 * 4 + 3, 0)];
    let t2 = modes.shapes[(6 * 13 + 3, 0)];
    assert!((t2 / t1 + rb[0] / rb[1]).abs() < 1e-6, "{}", t2 / t1);
}

#[test]
fn coupled_frequencies_move_continuously_with_mesh_stiffness() {
    // Rank-one PSD update K + s·k̄·v·vᵀ: every eigenvalue is non-decreasing in s and stays
    // below the next eigenvalue of the uncoupled problem (Weyl / Cauchy interlacing), and
    // the spectrum moves continuously from the uncoupled to the coupled one.
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let mesh = model.mesh.as_ref().unwrap();
    let n = model.dof_count();
    let eig = |scale: f64| {
        let k = &model.stiffness + mesh.global_matrix(n, scale * mesh.mean_normal_stiffness());
        undamped_modes(model.mass.as_ref(), k.as_ref())
            .unwrap()
            .omega2
    };
    let base = eig(0.0);
    let tol = 1e-11 * base[n - 1];
    let mut prev = base.clone();
    let steps = 200;
    for i in 0..=steps {
        // Geometric steps from 1e-6 of the mean up to the mean.
        let scale = 1e-6f64.powf(1.0 - i as f64 / steps as f64);
        let w2 = eig(scale);
        for j in 0..n {
            assert!(
                w2[j] >= prev[j] - tol,
                "ω²[{j}] fell: {} → {}",
                prev[j],
                w2[j]
            );
            if j + 1 < n {
                assert!(w2[j] <= base[j + 1] + tol, "interlacing broken at {j}");
            }
            let (f, fp) = (w2[j].max(0.0).sqrt(), prev[j].max(0.0).sqrt());
            if i > 0 && fp > 0.01 * 2.0 * PI {
                assert!(
                    (f - fp) / fp < 0.1,
                    "mode {j} jumped: {fp} → {f} rad/s at scale {scale}"
                );
            }
        }
        prev = w2;
    }
    // At the mean stiffness the free torsion of shaft 1 has become an elastic mode.
    let full = undamped_modes(
        model.mass.as_ref(),
        (&model.stiffness + model.mean_mesh_stiffness()).as_ref(),
    )
    .unwrap();
    assert_eq!(full.rigid, 0);
}

#[test]
fn coupled_modes_at_speed_are_reported() {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let km = model.mean_mesh_stiffness();
    for rpm in [0.0, 10_000.0] {
        let modes = rotor_modes_at_speed(&model, rpm * PI / 30.0, Some(km.as_ref()), None).unwrap();
        assert_eq!(modes.len(), model.dof_count());
        assert!(modes.iter().all(|m| m.damping_ratio.abs() < 1e-9));
    }
}
