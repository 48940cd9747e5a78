//! The reduction basis of the paper's rotor against its dense eigen-solution (second
//! method): M0-orthonormality, the Ritz values of the lowest modes, and the static
//! responses to unit loads lying in its span.

use faer::Mat;

use super::{Structure, reduction_basis};
use crate::analysis::modal::undamped_modes;
use crate::solver::banded::BlockBand;
use crate::spec::RotorSpec;
use crate::structure::RotorModel;

#[test]
fn basis_spans_the_lowest_modes_and_the_static_responses() {
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let n = model.dof_count();
    let mesh = model.mesh.as_ref().unwrap();
    // One band per shaft in node-major order (an order independent of the solver's).
    let half = n / 2;
    let id: Vec<usize> = (0..n).collect();
    let layout = BlockBand::layout(
        &[model.mass.as_ref(), model.stiffness.as_ref()],
        &id,
        &[half, half],
    )
    .unwrap();
    let m0 = BlockBand::from_dense(model.mass.as_ref(), &id, &layout);
    let k0 = BlockBand::from_dense(model.stiffness.as_ref(), &id, &layout);
    let v: Vec<f64> = mesh.v.iter().copied().collect();
    let kbar = mesh.mean_normal_stiffness();
    let structure = Structure {
        n,
        m0: &m0,
        k0: &k0,
        mesh: Some((&mesh.dofs[..], &v[..], kbar)),
    };
    let attach = [mesh.dofs[0], mesh.dofs[3], mesh.dofs[9]];
    let basis = reduction_basis(&structure, 20, &attach).unwrap();
    assert_eq!((basis.modes, basis.attachments, basis.r), (20, 3, 23));
    assert!(basis.residual < 1e-8, "{}", basis.residual);
    let t = Mat::from_fn(n, basis.r, |i, j| basis.column(j)[i]);
    let k_ref = &model.stiffness + model.mean_mesh_stiffness();
    let mtm = t.transpose() * &model.mass * &t;
    let ktk = t.transpose() * &k_ref * &t;
    let scale = max_abs(basis.omega2.iter().copied());
    for i in 0..basis.r {
        for j in 0..basis.r {
            let id = if i == j { 1.0 } else { 0.0 };
            assert!(
                (mtm[(i, j)] - id).abs() < 1e-10,
                "TᵀMT ({i}, {j}) = {}",
                mtm[(i, j)]
            );
            let d = if i == j { basis.omega2[i] } else { 0.0 };
            assert!((ktk[(i, j)] - d).abs() < 1e-9 * scale, "TᵀKT ({i}, {j})");
        }
    }
    // The lowest 20 Ritz values are the full model's eigenvalues (dense solver).
    let full = undamped_modes(model.mass.as_ref(), k_ref.as_ref()).unwrap();
    for j in 0..20 {
        let rel = (basis.omega2[j] - full.omega2[j]).abs() / full.omega2[j];
        assert!(
            rel < 1e-9,
            "mode {j}: {} vs {}",
            basis.omega2[j],
            full.omega2[j]
        );
    }
    // K_ref⁻¹ e_j of every attachment lies in span(T): its M-projection reproduces it.
    for &a in &attach {
        let mut e = Mat::<f64>::zeros(n, 1);
        e[(a, 0)] = 1.0;
        let x = k_ref.partial_piv_lu().solve(&e);
        let proj = &t * (t.transpose() * &model.mass * &x);
        let err = max_abs((0..n).map(|i| proj[(i, 0)] - x[(i, 0)]));
        assert!(
            err < 1e-8 * max_abs((0..n).map(|i| x[(i, 0)])),
            "attachment {a}: {err}"
        );
    }
}

use faer::linalg::solvers::Solve;

fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |a, b| a.max(b.abs()))
}
