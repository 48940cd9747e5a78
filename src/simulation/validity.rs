//! The configuration against the model's assumptions (docs/model.md#validity-warnings),
//! judged on the static (or quasi-static) state under the initial inputs: a linear mesh that
//! never separates, and small angles.

use crate::dof::{self, global_dof};
use crate::structure::RotorModel;

/// Largest static vibratory rotation |θx| that the small-angle linearization takes without
/// comment \[rad\] (sin θ = θ to 0.17 %, cos θ = 1 to 0.5 %).
pub const SMALL_ANGLE: f64 = 0.1;

/// What the static state shows about the model's assumptions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Validity {
    /// Growth of the centre distance at the mesh Δa = (r_2 − r_1)·ê_c \[m\] and the working
    /// depth r_a1 + r_a2 − a it must stay below \[m\] (None without a gear pair).
    pub centre_distance: Option<(f64, f64)>,
    /// The largest static vibratory rotation θx \[rad\] and its node (1-based).
    pub rotation: (f64, usize),
}

impl Validity {
    /// The checks on the static state `q` (model order) of `model`.
    pub fn of(model: &RotorModel, q: &[f64]) -> Self {
        let spec = &model.spec;
        let centre_distance =
            model
                .mesh
                .as_ref()
                .zip(spec.gear_pair.as_ref())
                .map(|(mesh, pair)| {
                    // Gear 2's centre lies along (cos φc, sin φc) in (y, z) from gear 1's.
                    let (c, s) = (pair.centre_line_angle.cos(), pair.centre_line_angle.sin());
                    let at = |node, axis| q[global_dof(node, axis)];
                    let growth = c * (at(pair.gear2_node, dof::Y) - at(pair.gear1_node, dof::Y))
                        + s * (at(pair.gear2_node, dof::Z) - at(pair.gear1_node, dof::Z));
                    let g = &mesh.geometry;
                    (
                        growth,
                        g.tip_radius[0] + g.tip_radius[1] - g.centre_distance,
                    )
                });
        let rotation = (1..=spec.node_count())
            .map(|node| (q[global_dof(node, dof::THETA_X)], node))
            .fold(
                (0.0_f64, 1),
                |a, b| if b.0.abs() > a.0.abs() { b } else { a },
            );
        Validity {
            centre_distance,
            rotation,
        }
    }

    /// One sentence per failed check, naming the quantity, its value and the limit.
    pub fn warnings(&self, model: &RotorModel) -> Vec<String> {
        let mut out = Vec::new();
        if let (Some((growth, depth)), Some(mesh)) = (self.centre_distance, &model.mesh) {
            if growth > depth {
                let g = &mesh.geometry;
                out.push(format!(
                    "the static load moves the gear centres apart by {:.3} mm at the mesh, \
                     beyond the working depth {:.3} mm (tip radii {:.3} + {:.3} mm − centre \
                     distance {:.3} mm): the teeth would separate, while the linear mesh keeps \
                     them in contact; stiffer or shorter shafts, or a lower torque, keep the \
                     model valid",
                    growth * 1e3,
                    depth * 1e3,
                    g.tip_radius[0] * 1e3,
                    g.tip_radius[1] * 1e3,
                    g.centre_distance * 1e3
                ));
            }
        }
        let (theta, node) = self.rotation;
        if theta.abs() > SMALL_ANGLE {
            out.push(format!(
                "the static vibratory rotation reaches θx = {theta:.3} rad at node {node}, \
                 beyond the small-angle range {SMALL_ANGLE} rad: the linear model composes it \
                 with the bending slopes as small angles and keeps the mesh at its nominal \
                 geometry"
            ));
        }
        out
    }
}
