//! The dense solve of the library's one-off systems (static solutions, consistent initial
//! accelerations, the dense reference step): LU with partial pivoting (faer).

use faer::Mat;
use faer::linalg::solvers::Solve;

use crate::error::AnalysisError;

/// x of A x = b (b one column); a non-finite result (a singular A) is an error.
pub(crate) fn solve(a: Mat<f64>, b: Mat<f64>) -> Result<Vec<f64>, AnalysisError> {
    let x = a.partial_piv_lu().solve(&b);
    let out: Vec<f64> = (0..x.nrows()).map(|i| x[(i, 0)]).collect();
    if out.iter().all(|v| v.is_finite()) {
        Ok(out)
    } else {
        Err(AnalysisError::EigenSolver(
            "singular system in a dense solve".into(),
        ))
    }
}
