//! The terms that turn with the gears, on a fixed basis: the mesh stiffness and damping
//! k_n(t)·v vᵀ, c_n·v vᵀ (`gear/mesh.rs`) and the eccentric masses' M_u, C_u, K_u, F_u
//! (`gear/eccentric_mass.rs`). With B = [v, (e_y, e_z, e_θx) per dynamic unbalance] the
//! effective matrix of a step is M*(t) = M*0 + B S(t) Bᵀ, S = βΔt²·diag(k_n(t) + a1 c_n,
//! 3 × 3 eccentric blocks): a rank ≤ 7 update of the constant factorization, the same for
//! the full and the reduced paths (docs/model.md#fast-solver).

use super::StepContext;
use super::state::Inputs;
use crate::dof::{self, global_dof};
use crate::gear::backlash::ContactState;
use crate::gear::eccentric_mass::{EccentricMass, UnbalanceModel};
use crate::gear::mesh::GearMesh;
use crate::solver::woodbury::woodbury_coefficients;

/// An unbalance on a gear node.
#[derive(Debug, Clone, Copy)]
pub(super) struct Unbalance {
    pub mass: EccentricMass,
    /// 1-based node.
    pub node: usize,
    /// Spin of its shaft per unit driver speed.
    pub ratio: f64,
}

impl Unbalance {
    /// The torsion angle θx of the gear in the model-order state `q`, about which the
    /// dynamic element is linearized (0 for the other models). The paper linearizes about
    /// θx = 0; its slender shafts twist the driver ≈ 1.1 rad under the static tooth load,
    /// far outside small angles, while a twist only turns the mass: linearizing about the
    /// current twist keeps |F_u| = m e Θ̇² whatever the static deflection.
    pub fn reference_twist(&self, model: UnbalanceModel, q: &[f64]) -> f64 {
        if model == UnbalanceModel::Dynamic {
            q[global_dof(self.node, dof::THETA_X)]
        } else {
            0.0
        }
    }

    /// The eccentric mass with its phase advanced by the reference twist.
    pub fn linearized(&self, twist: f64) -> EccentricMass {
        EccentricMass {
            phase: self.mass.phase + twist,
            ..self.mass
        }
    }

    /// Nominal rotation \[rad\], speed [rad/s] and acceleration [rad/s²] of the gear at the
    /// driver angle `angle` and `inputs`.
    pub fn nominal(&self, angle: f64, inputs: &Inputs) -> (f64, f64, f64) {
        (
            self.ratio * angle,
            self.ratio * inputs.speed,
            self.ratio * inputs.speed_rate,
        )
    }
}

/// What the time-varying terms of a step depend on besides the state.
pub(super) struct VaryingContext<'a> {
    pub mesh: Option<&'a GearMesh>,
    pub unbalances: &'a [Unbalance],
    pub model: UnbalanceModel,
    pub paper_faithful: bool,
    /// Driver angle \[rad\] and inputs at t_{n+1}.
    pub angle: f64,
    pub next: &'a Inputs,
    /// βΔt², γΔt.
    pub bdt2: f64,
    pub gdt: f64,
    /// The mesh's contact state over the step.
    pub contact: ContactState,
}

impl<'a> VaryingContext<'a> {
    /// The context of a step with βΔt² = `bdt2` and γΔt = `gdt`: the model's mesh and
    /// unbalances, the eccentric model, the driver angle and inputs at t_{n+1}.
    pub fn of(ctx: &StepContext<'a>, bdt2: f64, gdt: f64) -> Self {
        let (sys, step) = (ctx.sys, ctx.step);
        VaryingContext {
            mesh: sys.model.mesh.as_ref(),
            unbalances: &sys.unbalances,
            model: sys.options.unbalance_model,
            paper_faithful: sys.options.paper_faithful,
            angle: step.angle,
            next: &step.next,
            bdt2,
            gdt,
            contact: ctx.scalars.contact,
        }
    }
}

/// The time-varying terms at t_{n+1}, shared by the full and the reduced fast paths: fills
/// S (r × r, column-major; basis [v, (e_y, e_z, e_θx) per dynamic unbalance]; the mesh
/// column 0 when the flanks are apart) and, from
/// `ecc_state[g]` = (θ̃x, ṽθx, θx now) of unbalance g, its load on (x, y, z, θx):
/// F_u − ΔC ṽ − ΔK (q̃ − twist). Returns the mesh load k_n d̃ + c_n ḋ̃ for
/// `mesh_pred` = (vᵀq̃, vᵀṽ), to be applied as −v·load.
fn varying_terms(
    ctx: &VaryingContext<'_>,
    mesh_pred: (f64, f64),
    ecc_state: &[[f64; 3]],
    r: usize,
    s: &mut [f64],
    ecc_loads: &mut [[f64; 4]],
) -> f64 {
    let (bdt2, gdt) = (ctx.bdt2, ctx.gdt);
    s.iter_mut().for_each(|v| *v = 0.0);
    let mut load = 0.0;
    let mut col0 = 0;
    if let Some(mesh) = ctx.mesh {
        // F_n = a [k_n (δ + o) + c_n δ̇] in the step's contact state (`gear/backlash.rs`).
        let (a, o) = mesh.backlash.law(ctx.contact);
        let kn = a * mesh.normal_stiffness(mesh.mesh_phase(ctx.angle));
        let cn = a * mesh.damping;
        s[0] = bdt2 * kn + gdt * cn;
        load = kn * (mesh_pred.0 + o) + cn * mesh_pred.1;
        col0 = 1;
    }
    let dynamic = ctx.model == UnbalanceModel::Dynamic;
    for (g, ((u, st), out)) in ctx
        .unbalances
        .iter()
        .zip(ecc_state)
        .zip(ecc_loads.iter_mut())
        .enumerate()
    {
        let (th, thd, thdd) = u.nominal(ctx.angle, ctx.next);
        let twist = if dynamic { st[2] } else { 0.0 };
        let lr = u
            .linearized(twist)
            .varying_low_rank(th, thd, thdd, ctx.paper_faithful);
        if !dynamic {
            *out = [0.0, lr.f[1], lr.f[2], 0.0];
            continue;
        }
        // ΔC and ΔK live in the θx column only (their ThetaCross rows are zero). ΔK acts on
        // θ̃x − twist, except the paper's κ_u on the θx diagonal, which acts on θ̃x as
        // printed (`paper_faithful`; 0 otherwise).
        let (qx, vx) = (st[0] - twist, st[1]);
        for (i, o) in out.iter_mut().enumerate() {
            let at = if i == 3 { st[0] } else { qx };
            *o = lr.f[i] - lr.c.col[i] * vx - lr.k.col[i] * at;
        }
        // S block on (y, z, θx): βΔt²·(a0 ΔM + a1 ΔC + ΔK) = ΔM + γΔt ΔC + βΔt² ΔK.
        let e = lr.effective(1.0 / bdt2, gdt / bdt2).to_matrix();
        let c0 = col0 + 3 * g;
        for j in 0..3 {
            for i in 0..3 {
                s[(c0 + j) * r + c0 + i] = bdt2 * e[(1 + i, 1 + j)];
            }
        }
    }
    load
}

/// The step's time-varying terms and their Woodbury update, the same for both fast paths:
/// S (rank × rank), Bᵀy, the capacitance matrix and its solution, and per unbalance the
/// state in ([θ̃x, ṽθx, θx now]) and the load out (on x, y, z, θx).
#[derive(Debug, Clone)]
pub(super) struct Varying {
    rank: usize,
    col0: usize,
    s: Vec<f64>,
    pub bty: Vec<f64>,
    cap: Vec<f64>,
    pub x: Vec<f64>,
    pub ecc_state: Vec<[f64; 3]>,
    pub ecc_loads: Vec<[f64; 4]>,
}

impl Varying {
    /// Work for a basis of `rank` columns, the first `col0` of them the mesh's, and
    /// `unbalances` eccentric masses.
    pub fn new(rank: usize, col0: usize, unbalances: usize) -> Self {
        Varying {
            rank,
            col0,
            s: vec![0.0; rank * rank],
            bty: vec![0.0; rank],
            cap: vec![0.0; rank * rank],
            x: vec![0.0; rank],
            ecc_state: vec![[0.0; 3]; unbalances],
            ecc_loads: vec![[0.0; 4]; unbalances],
        }
    }

    /// S and the eccentric loads of the step from `ecc_state` ([`varying_terms`]); the
    /// mesh load for the predictors `mesh_pred`.
    pub fn fill(&mut self, ctx: &VaryingContext<'_>, mesh_pred: (f64, f64)) -> f64 {
        let (s, loads) = (&mut self.s, &mut self.ecc_loads);
        varying_terms(ctx, mesh_pred, &self.ecc_state, self.rank, s, loads)
    }

    /// x = (I + S BᵀZ)⁻¹ S (Bᵀy) from `bty` and the factorization's `btz`; `false` if the
    /// capacitance matrix is singular.
    pub fn coefficients(&mut self, btz: &[f64]) -> bool {
        let pair = (&mut self.cap[..], &mut self.x[..]);
        woodbury_coefficients(&self.s, btz, &self.bty, pair, self.rank, self.col0)
    }
}
