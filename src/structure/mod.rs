//! The constant structure: its elements (Timoshenko shafts, disks, bearings, axial stops,
//! load coupling, Rayleigh damping) and their global assembly. The analyses on it (modes,
//! harmonic response, statics, critical speeds, API 684) are `crate::analysis`.
//!
//! DOF numbering: node-major, nodes numbered along shaft 1 then shaft 2 ([`crate::dof`]).
//! Each shaft's matrices are a band of half-width 10; the gear mesh adds one 12×12 coupling (rank 1) between the gear
//! nodes, which later layers keep as a separate low-rank term k(t)·v·vᵀ instead of
//! re-assembling these constant matrices.
//!
//! The equation of motion of the constant structure is
//!   M q̈ + (C + Ω·G) q̇ + K q = F,
//! with Ω the driver speed [rad/s]; G already carries each shaft's signed speed ratio.

pub mod bearing;
pub mod cross_section;
pub mod disk;
pub mod load_coupling;
pub mod rayleigh;
pub mod timoshenko;

use faer::Mat;
use nalgebra::SMatrix;

use crate::dof::{self, NODE_DOF, global_dof};
use crate::error::AnalysisError;
use crate::gear::mesh::GearMesh;
use crate::solver::dense_lu;
use crate::spec::error::SpecError;
use crate::spec::{DriveMode, LoadCouplingSpec, RotorSpec};
use bearing::{axial_stop_matrices, bearing_matrices};
use disk::Disk;
use load_coupling::load_coupling_matrices;
use rayleigh::Rayleigh;
use timoshenko::TimoshenkoElement;

/// A shaft element placed in the global model.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedElement {
    /// 0-based shaft index.
    pub shaft: usize,
    /// 1-based global node of the element's first end (the second is `node + 1`).
    pub node: usize,
    pub element: TimoshenkoElement,
}

/// The assembled constant structure (dense faer matrices; n = 6 × nodes).
#[derive(Debug, Clone)]
pub struct RotorModel {
    pub spec: RotorSpec,
    pub elements: Vec<PlacedElement>,
    /// Mass M [kg, kg·m²].
    pub mass: Mat<f64>,
    /// Stiffness K [N/m, N·m/rad] of shafts, bearings, stops and the load coupling.
    pub stiffness: Mat<f64>,
    /// Discrete damping C of bearings, stops and the load coupling [N·s/m, N·m·s/rad].
    pub damping: Mat<f64>,
    /// Gyroscopic matrix per unit driver speed [kg·m²] (skew), speed ratios included.
    pub gyroscopic: Mat<f64>,
    /// The gear mesh, kept apart from K and C: k(t)·v·vᵀ and c_m·v·vᵀ.
    pub mesh: Option<GearMesh>,
}

fn add_block<const R: usize>(target: &mut Mat<f64>, first: usize, block: &SMatrix<f64, R, R>) {
    for j in 0..R {
        for i in 0..R {
            target[(first + i, first + j)] += block[(i, j)];
        }
    }
}

/// The load coupling to the dynamometer, assembled in the dynamometer mode only.
pub fn dynamometer_coupling(spec: &RotorSpec) -> Option<LoadCouplingSpec> {
    spec.load_coupling
        .clone()
        .filter(|_| spec.drive.mode == DriveMode::Dynamometer)
}

/// The drive coupling from the drive node to the speed source, in the speed-driven mode
/// only: a torsional spring–damper to ground in the vibratory coordinates, as the load
/// coupling is.
pub fn drive_coupling(spec: &RotorSpec) -> Option<LoadCouplingSpec> {
    (spec.drive.mode == DriveMode::Speed).then_some(LoadCouplingSpec {
        node: spec.drive_node,
        stiffness: spec.drive.stiffness,
        damping: spec.drive.damping,
    })
}

impl RotorModel {
    /// Validate the specification and assemble M, K, C and G.
    pub fn new(spec: &RotorSpec) -> Result<Self, SpecError> {
        spec.validate()?;
        let n = NODE_DOF * spec.node_count();
        let mut mass = Mat::zeros(n, n);
        let mut stiffness = Mat::zeros(n, n);
        let mut damping = Mat::zeros(n, n);
        let mut gyroscopic = Mat::zeros(n, n);
        let mut elements = Vec::new();

        for (s, shaft) in spec.shafts.iter().enumerate() {
            let first_node = *spec.shaft_nodes(s).start();
            let ratio = spec.speed_ratio(s);
            for (e, el_spec) in shaft.elements.iter().enumerate() {
                let element = TimoshenkoElement::new(el_spec, &shaft.material);
                let node = first_node + e;
                let at = global_dof(node, 0);
                add_block(&mut mass, at, &element.mass());
                add_block(&mut stiffness, at, &element.stiffness());
                add_block(&mut gyroscopic, at, &(element.gyroscopic() * ratio));
                elements.push(PlacedElement {
                    shaft: s,
                    node,
                    element,
                });
            }
        }
        for d in &spec.disks {
            let disk = Disk::from(d);
            let ratio = spec.speed_ratio(spec.shaft_of_node(d.node).unwrap_or(0));
            let at = global_dof(d.node, 0);
            add_block(&mut mass, at, &disk.mass_matrix());
            add_block(&mut gyroscopic, at, &(disk.gyroscopic_matrix() * ratio));
        }
        // The driving machine's inertia sits at the drive node, the driven machine's at the
        // load node, in every mode.
        let d = global_dof(spec.drive_node, dof::THETA_X);
        mass[(d, d)] += spec.drive.drive_inertia;
        if let Some(l) = &spec.load_coupling {
            let d = global_dof(l.node, dof::THETA_X);
            mass[(d, d)] += spec.drive.load_inertia;
        }
        let couplings = [dynamometer_coupling(spec), drive_coupling(spec)];
        let supports = spec
            .bearings
            .iter()
            .map(|b| (b.node, bearing_matrices(b)))
            .chain(
                spec.axial_stops
                    .iter()
                    .map(|a| (a.node, axial_stop_matrices(a))),
            )
            .chain(
                couplings
                    .iter()
                    .flatten()
                    .map(|l| (l.node, load_coupling_matrices(l))),
            );
        for (node, (k, c)) in supports {
            let at = global_dof(node, 0);
            add_block(&mut stiffness, at, &k);
            add_block(&mut damping, at, &c);
        }
        Ok(RotorModel {
            spec: spec.clone(),
            elements,
            mass,
            stiffness,
            damping,
            gyroscopic,
            mesh: GearMesh::new(spec)?,
        })
    }

    /// The mean mesh stiffness k̄_n·v·vᵀ as a global matrix (zero without a gear pair), for
    /// modal analysis of the coupled system.
    pub fn mean_mesh_stiffness(&self) -> Mat<f64> {
        let n = self.dof_count();
        match &self.mesh {
            Some(m) => m.global_matrix(n, m.mean_normal_stiffness()),
            None => Mat::zeros(n, n),
        }
    }

    /// The constant damping C0 the simulation integrates with (docs/model.md#rayleigh-damping):
    /// Rayleigh α1 M + α2 K of the structural M and K (no mesh, no unbalance masses) plus the
    /// discrete dampers of bearings, stops and couplings [N·s/m, N·m·s/rad]. The mesh damping
    /// c_n v vᵀ is kept apart, as the mesh stiffness is.
    pub fn constant_damping(&self, rayleigh: &Rayleigh) -> Mat<f64> {
        rayleigh.matrix(self.mass.as_ref(), self.stiffness.as_ref()) + &self.damping
    }

    /// Static displacement (model order) \[m, rad\] under the load `f` \[N, N·m\]:
    /// (K + k̄_n v vᵀ) q = f, the mean mesh, dense LU with partial pivoting (faer). The one
    /// static solve of the library: the simulation's start (`simulation/dense.rs`) and
    /// [`crate::analysis::statics`] both call it. A singular system (a free rigid-body motion) is an error.
    pub fn static_displacement(&self, f: &[f64]) -> Result<Vec<f64>, AnalysisError> {
        let k = &self.stiffness + self.mean_mesh_stiffness();
        dense_lu::solve(k, Mat::from_fn(f.len(), 1, |i, _| f[i]))
    }

    /// Number of DOF.
    pub fn dof_count(&self) -> usize {
        self.mass.nrows()
    }

    /// 0-based shaft index of a global DOF.
    pub fn shaft_of_dof(&self, dof: usize) -> usize {
        self.spec.shaft_of_node(dof / NODE_DOF + 1).unwrap_or(0)
    }

    /// Half bandwidth of the assembled constant matrices (largest |i − j| of a non-zero).
    pub fn half_bandwidth(&self) -> usize {
        let n = self.dof_count();
        let mut hb = 0;
        for j in 0..n {
            for i in 0..n {
                let nz = self.mass[(i, j)] != 0.0
                    || self.stiffness[(i, j)] != 0.0
                    || self.gyroscopic[(i, j)] != 0.0
                    || self.damping[(i, j)] != 0.0;
                if nz {
                    hb = hb.max(i.abs_diff(j));
                }
            }
        }
        hb
    }
}
