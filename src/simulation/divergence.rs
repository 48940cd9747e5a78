//! The divergence check of a step's result on the full model's DOFs (full fast path and
//! dense reference; the reduced path bounds q = T η from η instead, `reduced.rs`).

use super::StepError;
use crate::dof;

/// A displacement beyond `limit` [m or rad] or a non-finite value is divergence. The
/// vectors [q, q̇, q̈] are in either DOF order: solver position k holds model DOF `perm[k]`
/// at index `at(k)` of them. The DOF named is the first beyond the limit in solver order.
pub(super) fn check_divergence(
    [q, qd, qdd]: [&[f64]; 3],
    at: impl Fn(usize) -> usize,
    perm: &[usize],
    limit: f64,
    time: f64,
    step: u64,
) -> Result<(), StepError> {
    // One branch-free pass on the common path: v·0 is NaN exactly for a non-finite v, so
    // `nan` stays 0 iff every value is finite; `over` counts |q| > limit.
    let (mut nan, mut over) = (0.0f64, 0usize);
    for &v in q {
        nan += v * 0.0;
        over += usize::from(v.abs() > limit);
    }
    for &v in qd.iter().chain(qdd) {
        nan += v * 0.0;
    }
    let ok = nan == 0.0 && over == 0;
    if ok {
        return Ok(());
    }
    if let Some((i, v)) = perm
        .iter()
        .enumerate()
        .map(|(k, &m)| (m, q[at(k)]))
        .find(|(_, v)| !v.is_finite() || v.abs() > limit)
    {
        return Err(StepError::Diverged {
            time,
            step,
            reason: format!(
                "{} = {v:e} beyond the limit {limit} or not finite",
                dof::describe(i)
            ),
        });
    }
    if qd.iter().chain(qdd).any(|v| !v.is_finite()) {
        return Err(StepError::Diverged {
            time,
            step,
            reason: "non-finite velocity or acceleration".into(),
        });
    }
    Ok(())
}
