//! Rotor specification: the two-shaft helical stage as data (serde/JSON), with validation,
//! below the physics that uses it: the gear pair's data are its tooth geometry
//! ([`gear_geometry`], ISO 21771: the parameters and what follows from them, which the
//! validation needs to refuse a pair that cannot mesh) and its mesh stiffness model
//! ([`mesh_model`], [`mesh_table`]).
//!
//! Node numbers in the specification are **1-based and global**, as in the paper:
//! shaft 1 holds nodes 1..=n1+1, shaft 2 the next n2+1 nodes. All quantities are SI.

pub mod error;
pub mod gear_geometry;
pub mod mesh_model;
pub mod mesh_table;

use serde::{Deserialize, Serialize};

use crate::checks::Rule;
use error::{Field, SpecError};
use gear_geometry::{GearGeometry, GearParams};
use mesh_model::MeshModel;
use mesh_table::validate_table;

/// Isotropic linear-elastic shaft material.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Young's modulus E \[Pa\].
    #[serde(rename = "E")]
    pub youngs_modulus: f64,
    /// Poisson's ratio ν [-].
    pub nu: f64,
    /// Density ρ [kg/m³].
    pub rho: f64,
    /// Uniaxial yield strength \[Pa\] (used by the stress criteria's safety factor).
    pub yield_strength: f64,
    /// Fatigue limit in rotating bending, polished specimen \[Pa\] (the fatigue safety;
    /// default 0.5·R_m of 17CrNiMo6: Shigley ch. 6, S′e = 0.5·S_ut; DIN 743-3, σ_bW = 0.5·σ_B).
    #[serde(default = "Material::default_endurance_limit")]
    pub endurance_limit: f64,
    /// Ultimate tensile strength R_m \[Pa\] (default 1080 MPa: 17CrNiMo6 blank hardened,
    /// EN 10084 minimum).
    #[serde(default = "Material::default_tensile_strength")]
    pub tensile_strength: f64,
}

impl Material {
    /// Shear modulus G = E / (2(1 + ν)) \[Pa\].
    pub fn shear_modulus(&self) -> f64 {
        self.youngs_modulus / (2.0 * (1.0 + self.nu))
    }

    /// 17CrNiMo6 steel of the paper (Section 4; its fatigue data from EN 10084 and 0.5·R_m).
    pub fn paper_steel() -> Self {
        Material {
            youngs_modulus: 2.1e11,
            nu: 0.3,
            rho: 7850.0,
            yield_strength: 835e6,
            endurance_limit: Self::default_endurance_limit(),
            tensile_strength: Self::default_tensile_strength(),
        }
    }

    /// 0.5 × 1080 MPa \[Pa\] (see [`Material::endurance_limit`]).
    pub fn default_endurance_limit() -> f64 {
        540e6
    }

    /// 1080 MPa \[Pa\] (see [`Material::tensile_strength`]).
    pub fn default_tensile_strength() -> f64 {
        1080e6
    }
}

/// One Timoshenko beam element of a shaft (circular, optionally hollow, section).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElementSpec {
    /// Element length L \[m\].
    pub length: f64,
    /// Outer radius r_o \[m\].
    pub outer_radius: f64,
    /// Inner radius r_i \[m\]; 0 for a solid section.
    #[serde(default)]
    pub inner_radius: f64,
}

/// A shaft: a chain of elements along +x sharing one material.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    pub material: Material,
    pub elements: Vec<ElementSpec>,
    /// Spin of this shaft per unit driver speed Ω [-], signed about +x.
    /// Default: +1 for shaft 1 (the driver), −z1/z2 for shaft 2 (external mesh turns it
    /// the opposite way); a second shaft without a gear pair needs it given.
    #[serde(default)]
    pub speed_ratio: Option<f64>,
}

impl ShaftSpec {
    /// A uniform shaft of `n` equal elements.
    pub fn uniform(material: Material, length: f64, radius: f64, n: usize) -> Self {
        let element = ElementSpec {
            length: length / n as f64,
            outer_radius: radius,
            inner_radius: 0.0,
        };
        ShaftSpec {
            material,
            elements: vec![element; n],
            speed_ratio: None,
        }
    }
}

/// A rigid disk (gear body) at a node: mass and inertias [kg, kg·m²].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiskSpec {
    /// 1-based global node.
    pub node: usize,
    /// Mass m \[kg\].
    pub mass: f64,
    /// Diametral moment of inertia I_d [kg·m²] (about y and z).
    pub id: f64,
    /// Polar moment of inertia I_p [kg·m²] (about x).
    pub ip: f64,
}

/// A linear bearing at a node: lateral 2×2 stiffness and damping on (y, z), optional axial
/// and torsional terms. Force on the shaft F = −k q − c q̇.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    /// 1-based global node.
    pub node: usize,
    /// Lateral stiffness [N/m].
    pub kyy: f64,
    #[serde(default)]
    pub kyz: f64,
    #[serde(default)]
    pub kzy: f64,
    pub kzz: f64,
    /// Lateral damping [N·s/m].
    #[serde(default)]
    pub cyy: f64,
    #[serde(default)]
    pub cyz: f64,
    #[serde(default)]
    pub czy: f64,
    #[serde(default)]
    pub czz: f64,
    /// Axial stiffness [N/m] and damping [N·s/m].
    #[serde(default)]
    pub kxx: f64,
    #[serde(default)]
    pub cxx: f64,
    /// Torsional stiffness [N·m/rad] and damping [N·m·s/rad] to ground.
    #[serde(default)]
    pub ktt: f64,
    #[serde(default)]
    pub ctt: f64,
}

/// An axial stop: an axial spring–damper to ground at a node (docs/model.md#bearings-and-axial-stops: carries the helical
/// axial force, which the paper's radial bearings cannot).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxialStopSpec {
    /// 1-based global node.
    pub node: usize,
    /// Axial stiffness [N/m].
    pub stiffness: f64,
    /// Axial damping [N·s/m].
    #[serde(default)]
    pub damping: f64,
}

/// Torsional load coupling (docs/model.md#torsional-load-coupling): a torsional spring–damper from a node to a load
/// whose far end turns at the nominal speed of that shaft, so it acts on the vibratory
/// angle θx of the node alone. Torque through it = k θx + c θ̇x.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadCouplingSpec {
    /// 1-based global node.
    pub node: usize,
    /// Torsional stiffness [N·m/rad].
    pub stiffness: f64,
    /// Torsional damping [N·m·s/rad].
    #[serde(default)]
    pub damping: f64,
}

/// How the train is driven and loaded (docs/model.md#drive-modes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DriveMode {
    /// The speed is prescribed (the driver speed input); the load coupling ties the last
    /// node to a dynamometer turning at the driven speed. The paper's set-up.
    #[default]
    Dynamometer,
    /// The drive torque and the load torque act on a free train: its rotation is a state.
    Torque,
    /// A speed source drives the drive node through the drive coupling; the load torque
    /// acts at the load node.
    Speed,
}

impl DriveMode {
    /// The integer codes in words (the FMU's `drive.mode` description quotes them).
    pub const CODES: &'static str = "0 dynamometer, 1 torque-driven, 2 speed-driven";

    /// The integer code of the mode ([`Self::CODES`]).
    pub fn code(self) -> i64 {
        match self {
            DriveMode::Dynamometer => 0,
            DriveMode::Torque => 1,
            DriveMode::Speed => 2,
        }
    }

    /// The mode of an integer code ([`Self::CODES`]).
    pub fn from_code(code: i64) -> Option<Self> {
        match code {
            0 => Some(DriveMode::Dynamometer),
            1 => Some(DriveMode::Torque),
            2 => Some(DriveMode::Speed),
            _ => None,
        }
    }
}

/// The drive and the driven machine: the mode, the drive coupling of the speed-driven mode
/// (a torsional spring–damper from the drive node to the speed source), the driving
/// machine's inertia at the drive node (a motor's rotor) and the driven machine's at the
/// load node (the load coupling's node).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DriveSpec {
    pub mode: DriveMode,
    /// Drive coupling stiffness \[N·m/rad\] (speed-driven mode).
    pub stiffness: f64,
    /// Drive coupling damping \[N·m·s/rad\] (speed-driven mode).
    pub damping: f64,
    /// Inertia of the driving machine at the drive node \[kg·m²\] (every mode).
    pub drive_inertia: f64,
    /// Inertia of the driven machine at the load node \[kg·m²\] (every mode).
    pub load_inertia: f64,
}

impl Default for DriveSpec {
    /// The dynamometer; a speed-driven drive coupling of 1e7 N·m/rad, undamped (its mode
    /// against the drive node's own inertia lies far above the mesh frequency); no load
    /// inertia.
    fn default() -> Self {
        DriveSpec {
            mode: DriveMode::Dynamometer,
            stiffness: 1e7,
            damping: 0.0,
            drive_inertia: 0.0,
            load_inertia: 0.0,
        }
    }
}

/// An eccentric (unbalance) point mass on a gear node (paper Section 2.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnbalanceSpec {
    /// 1-based global node (a gear node).
    pub node: usize,
    /// Unbalance mass m_u \[kg\].
    pub mass: f64,
    /// Eccentricity e \[m\].
    pub eccentricity: f64,
    /// Initial angle of the mass from +y toward +z \[rad\].
    #[serde(default)]
    pub phase: f64,
}

/// The whole rotor–bearing system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// One or two shafts; shaft 1 is the driver.
    pub shafts: Vec<ShaftSpec>,
    #[serde(default)]
    pub disks: Vec<DiskSpec>,
    #[serde(default)]
    pub bearings: Vec<BearingSpec>,
    #[serde(default)]
    pub axial_stops: Vec<AxialStopSpec>,
    #[serde(default)]
    pub load_coupling: Option<LoadCouplingSpec>,
    /// 1-based node where the drive torque acts (torsion θx).
    pub drive_node: usize,
    /// The helical gear pair (absent: two independent shafts).
    #[serde(default)]
    pub gear_pair: Option<GearPairSpec>,
    /// Eccentric masses on the gears.
    #[serde(default)]
    pub unbalances: Vec<UnbalanceSpec>,
    /// The drive mode, the drive coupling and the load inertia.
    #[serde(default)]
    pub drive: DriveSpec,
}

/// The helical gear pair: where the gears sit, their geometry and the mesh model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearPairSpec {
    /// 1-based node of gear 1 (driver, on shaft 1).
    pub gear1_node: usize,
    /// 1-based node of gear 2 (driven, on shaft 2).
    pub gear2_node: usize,
    /// Tooth geometry (ISO 21771 inputs).
    pub gears: GearParams,
    /// Direction of gear 2's centre seen from gear 1, from +y toward +z \[rad\] (ψ, docs/model.md#mesh-coupling).
    #[serde(default)]
    pub centre_line_angle: f64,
    /// +1: gear 1 drives with positive torque about +x (drive flank); −1: the other flank.
    #[serde(default = "one")]
    pub drive_direction: f64,
    /// Mesh damping ratio ζ_m [-] (c_m = 2ζ_m√(k m_e)).
    #[serde(default = "default_mesh_damping")]
    pub mesh_damping_ratio: f64,
    /// Mesh stiffness model code ([`MeshModel::CODES`]; 2 needs `mesh_table`).
    #[serde(default = "one_i64")]
    pub mesh_model: i64,
    /// Table of (mesh phase \[rad\] in [0, 2π), transverse stiffness [N/m]) for model 2.
    #[serde(default)]
    pub mesh_table: Option<Vec<(f64, f64)>>,
    /// Torque on gear 1 for ISO 6336's low-load correction of c′ [N·m].
    #[serde(default = "paper_torque")]
    pub nominal_torque: f64,
    /// Normal backlash j_bn along the contact normal \[m\] (0: the linear mesh, which never
    /// separates; `gear/backlash.rs`).
    #[serde(default)]
    pub backlash: f64,
}

fn one() -> f64 {
    1.0
}
fn one_i64() -> i64 {
    1
}
fn default_mesh_damping() -> f64 {
    0.05
}
fn paper_torque() -> f64 {
    126.0
}

impl GearPairSpec {
    /// Check the pair's own fields: the scalars, the tooth geometry (a pair that cannot
    /// mesh is refused, ISO 21771) and the stiffness model's code and table.
    pub fn validate(&self) -> Result<(), SpecError> {
        let at = |name| Field::GearPair { name };
        let d = self.drive_direction;
        if d != 1.0 && d != -1.0 {
            return Err(SpecError::invalid(
                at("drive_direction"),
                d,
                "must be +1 or -1",
            ));
        }
        check(
            at("mesh_damping_ratio"),
            self.mesh_damping_ratio,
            Rule::NonNegative,
        )?;
        check(
            at("centre_line_angle"),
            self.centre_line_angle,
            Rule::Finite,
        )?;
        check(at("nominal_torque"), self.nominal_torque, Rule::Positive)?;
        check(at("backlash"), self.backlash, Rule::NonNegative)?;
        GearGeometry::new(&self.gears)?;
        self.stiffness_model()?;
        Ok(())
    }

    /// The mesh stiffness model of `mesh_model` (code) and `mesh_table`, table validated.
    pub fn stiffness_model(&self) -> Result<MeshModel, SpecError> {
        let model = MeshModel::from_code(self.mesh_model, self.mesh_table.clone())?;
        if let MeshModel::Table(points) = &model {
            validate_table(points)?;
        }
        Ok(model)
    }

    /// The paper's pair (Tables 1–2; docs/model.md#the-papers-case) at nodes 5 and 14.
    pub fn paper() -> Self {
        GearPairSpec {
            gear1_node: 5,
            gear2_node: 14,
            gears: GearParams::paper(),
            centre_line_angle: 0.0,
            drive_direction: 1.0,
            mesh_damping_ratio: default_mesh_damping(),
            mesh_model: 1,
            mesh_table: None,
            nominal_torque: paper_torque(),
            backlash: 0.0,
        }
    }
}

/// The parameters of a two-equal-shaft stage (the FMU's parameter set, docs/variables.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StageParams {
    /// Length of each shaft \[m\].
    pub shaft_length: f64,
    /// Radius of each shaft \[m\].
    pub shaft_radius: f64,
    /// Elements per shaft (even: the gear sits at the middle node).
    pub shaft_elements: usize,
    pub material: Material,
    /// Bearing coefficients (node fields unused) [N/m, N·s/m].
    pub bearing: BearingSpec,
    /// Axial stop stiffness at the first node of each shaft [N/m].
    pub kx_stop: f64,
    /// Gear bodies (node fields unused).
    pub gear1: DiskSpec,
    pub gear2: DiskSpec,
    /// Gear pair (node fields unused).
    pub gear_pair: GearPairSpec,
    /// Unbalances on gear 1 and gear 2 (node fields unused).
    pub unbalance1: UnbalanceSpec,
    pub unbalance2: UnbalanceSpec,
    /// Load coupling [N·m/rad, N·m·s/rad].
    pub load_stiffness: f64,
    pub load_damping: f64,
    /// The drive mode, drive coupling and load inertia.
    pub drive: DriveSpec,
}

impl StageParams {
    /// The paper's case (Section 4, Tables 1–2; docs/model.md#defaults-and-their-sources).
    pub fn paper() -> Self {
        let unbalance = UnbalanceSpec {
            node: 0,
            mass: 0.2,
            eccentricity: 0.02,
            phase: 0.0,
        };
        StageParams {
            shaft_length: 1.0,
            shaft_radius: 0.015,
            shaft_elements: 8,
            material: Material::paper_steel(),
            bearing: BearingSpec {
                node: 0,
                kyy: 2.0e8,
                kzz: 4.0e8,
                ..BearingSpec::default()
            },
            kx_stop: 1e8,
            gear1: DiskSpec {
                node: 0,
                mass: 9.20,
                id: 0.03,
                ip: 0.06,
            },
            gear2: DiskSpec {
                node: 0,
                mass: 46.20,
                id: 0.50,
                ip: 0.98,
            },
            gear_pair: GearPairSpec::paper(),
            unbalance1: unbalance.clone(),
            unbalance2: unbalance,
            load_stiffness: 1e5,
            load_damping: 0.0,
            drive: DriveSpec::default(),
        }
    }
}

impl RotorSpec {
    /// The paper's case (Section 4; docs/model.md#the-papers-case): two 1 m shafts of 8 elements, r = 15 mm,
    /// bearings at nodes 1, 9, 10, 18, gears at nodes 5 and 14, axial stops at 1 and 10,
    /// load coupling at node 18, drive torque at node 1.
    pub fn paper() -> Self {
        RotorSpec::from_stage(&StageParams::paper())
    }

    /// A two-shaft stage of equal uniform shafts: bearings at the shaft ends, gears and
    /// unbalances at mid-shaft (node n/2 + 1 of each shaft), axial stops at the first node
    /// of each shaft, load coupling at the last node of shaft 2, drive at node 1.
    pub fn from_stage(p: &StageParams) -> Self {
        let n = p.shaft_elements;
        let shaft = ShaftSpec::uniform(p.material.clone(), p.shaft_length, p.shaft_radius, n);
        let first2 = n + 2;
        let (g1, g2) = (n / 2 + 1, first2 + n / 2);
        let bearing = |node| BearingSpec {
            node,
            kyy: p.bearing.kyy,
            kyz: p.bearing.kyz,
            kzy: p.bearing.kzy,
            kzz: p.bearing.kzz,
            cyy: p.bearing.cyy,
            czz: p.bearing.czz,
            ..BearingSpec::default()
        };
        let stop = |node| AxialStopSpec {
            node,
            stiffness: p.kx_stop,
            damping: 0.0,
        };
        let disk = |node, d: &DiskSpec| DiskSpec { node, ..d.clone() };
        let unbalance = |node, u: &UnbalanceSpec| UnbalanceSpec { node, ..u.clone() };
        RotorSpec {
            shafts: vec![shaft.clone(), shaft],
            disks: vec![disk(g1, &p.gear1), disk(g2, &p.gear2)],
            bearings: vec![
                bearing(1),
                bearing(n + 1),
                bearing(first2),
                bearing(2 * n + 2),
            ],
            axial_stops: vec![stop(1), stop(first2)],
            load_coupling: Some(LoadCouplingSpec {
                node: 2 * n + 2,
                stiffness: p.load_stiffness,
                damping: p.load_damping,
            }),
            drive_node: 1,
            gear_pair: Some(GearPairSpec {
                gear1_node: g1,
                gear2_node: g2,
                ..p.gear_pair.clone()
            }),
            unbalances: vec![unbalance(g1, &p.unbalance1), unbalance(g2, &p.unbalance2)],
            drive: p.drive,
        }
    }

    /// Parse and validate a JSON specification.
    pub fn from_json(text: &str) -> Result<Self, SpecError> {
        let spec: RotorSpec =
            serde_json::from_str(text).map_err(|e| SpecError::Json(e.to_string()))?;
        spec.validate()?;
        Ok(spec)
    }

    /// Total number of nodes (each shaft has one more node than elements).
    pub fn node_count(&self) -> usize {
        self.shafts.iter().map(|s| s.elements.len() + 1).sum()
    }

    /// 1-based global node range of shaft `s` (0-based shaft index).
    pub fn shaft_nodes(&self, s: usize) -> std::ops::RangeInclusive<usize> {
        let first = 1 + self.shafts[..s]
            .iter()
            .map(|sh| sh.elements.len() + 1)
            .sum::<usize>();
        first..=first + self.shafts[s].elements.len()
    }

    /// 0-based shaft index holding a 1-based node, if any.
    pub fn shaft_of_node(&self, node: usize) -> Option<usize> {
        (0..self.shafts.len()).find(|&s| self.shaft_nodes(s).contains(&node))
    }

    /// Spin of shaft `s` per unit driver speed (signed about +x).
    pub fn speed_ratio(&self, s: usize) -> f64 {
        if let Some(r) = self.shafts[s].speed_ratio {
            return r;
        }
        match (s, &self.gear_pair) {
            (0, _) => 1.0,
            (_, Some(g)) => -(g.gears.teeth[0] as f64) / (g.gears.teeth[1] as f64),
            (_, None) => f64::NAN,
        }
    }

    /// Shaft `s` alone with the disks, bearings, stops and coupling on it, nodes renumbered
    /// from 1, spinning at its speed ratio; the gear pair is dropped (no mesh).
    pub fn single_shaft(&self, s: usize) -> RotorSpec {
        let range = self.shaft_nodes(s);
        let offset = range.start() - 1;
        let keep = |node: usize| range.contains(&node);
        let mut shaft = self.shafts[s].clone();
        shaft.speed_ratio = Some(self.speed_ratio(s));
        RotorSpec {
            shafts: vec![shaft],
            disks: (self.disks.iter().filter(|d| keep(d.node)))
                .map(|d| DiskSpec {
                    node: d.node - offset,
                    ..d.clone()
                })
                .collect(),
            bearings: (self.bearings.iter().filter(|b| keep(b.node)))
                .map(|b| BearingSpec {
                    node: b.node - offset,
                    ..b.clone()
                })
                .collect(),
            axial_stops: (self.axial_stops.iter().filter(|a| keep(a.node)))
                .map(|a| AxialStopSpec {
                    node: a.node - offset,
                    ..a.clone()
                })
                .collect(),
            load_coupling: (self.load_coupling.iter().filter(|l| keep(l.node)))
                .map(|l| LoadCouplingSpec {
                    node: l.node - offset,
                    ..l.clone()
                })
                .next(),
            drive_node: 1,
            gear_pair: None,
            unbalances: (self.unbalances.iter().filter(|u| keep(u.node)))
                .map(|u| UnbalanceSpec {
                    node: u.node - offset,
                    ..u.clone()
                })
                .collect(),
            drive: DriveSpec::default(),
        }
    }

    /// Check every field; the first offending one is reported with its path and value.
    /// Cheap: nothing is assembled and no stiffness model is built.
    pub fn validate(&self) -> Result<(), SpecError> {
        if self.shafts.is_empty() || self.shafts.len() > 2 {
            return Err(SpecError::ShaftCount(self.shafts.len()));
        }
        for (s, shaft) in self.shafts.iter().enumerate() {
            validate_shaft(s, shaft)?;
        }
        let nodes = self.node_count();
        let check_node = |field: Field, node: usize| -> Result<(), SpecError> {
            if node == 0 || node > nodes {
                Err(SpecError::NodeOutOfRange { field, node, nodes })
            } else {
                Ok(())
            }
        };
        for (index, d) in self.disks.iter().enumerate() {
            let at = |name| Field::Disk { index, name };
            check_node(at("node"), d.node)?;
            check(at("mass"), d.mass, Rule::Positive)?;
            check(at("id"), d.id, Rule::NonNegative)?;
            check(at("ip"), d.ip, Rule::NonNegative)?;
        }
        for (index, b) in self.bearings.iter().enumerate() {
            let at = |name| Field::Bearing { index, name };
            check_node(at("node"), b.node)?;
            for (name, v, rule) in [
                ("kyy", b.kyy, Rule::NonNegative),
                ("kzz", b.kzz, Rule::NonNegative),
                ("kxx", b.kxx, Rule::NonNegative),
                ("ktt", b.ktt, Rule::NonNegative),
                ("cyy", b.cyy, Rule::NonNegative),
                ("czz", b.czz, Rule::NonNegative),
                ("cxx", b.cxx, Rule::NonNegative),
                ("ctt", b.ctt, Rule::NonNegative),
                ("kyz", b.kyz, Rule::Finite),
                ("kzy", b.kzy, Rule::Finite),
                ("cyz", b.cyz, Rule::Finite),
                ("czy", b.czy, Rule::Finite),
            ] {
                check(at(name), v, rule)?;
            }
        }
        for (index, a) in self.axial_stops.iter().enumerate() {
            let at = |name| Field::AxialStop { index, name };
            check_node(at("node"), a.node)?;
            check(at("stiffness"), a.stiffness, Rule::Positive)?;
            check(at("damping"), a.damping, Rule::NonNegative)?;
        }
        if let Some(l) = &self.load_coupling {
            let at = |name| Field::LoadCoupling { name };
            check_node(at("node"), l.node)?;
            check(at("stiffness"), l.stiffness, Rule::Positive)?;
            check(at("damping"), l.damping, Rule::NonNegative)?;
        }
        for (index, u) in self.unbalances.iter().enumerate() {
            let at = |name| Field::Unbalance { index, name };
            check_node(at("node"), u.node)?;
            check(at("mass"), u.mass, Rule::NonNegative)?;
            check(at("eccentricity"), u.eccentricity, Rule::NonNegative)?;
            check(at("phase"), u.phase, Rule::Finite)?;
        }
        check_node(Field::DriveNode, self.drive_node)?;
        let d = &self.drive;
        for (name, value) in [
            ("drive_inertia", d.drive_inertia),
            ("load_inertia", d.load_inertia),
        ] {
            check(Field::Drive { name }, value, Rule::NonNegative)?;
        }
        if d.mode == DriveMode::Speed {
            check(
                Field::Drive { name: "stiffness" },
                d.stiffness,
                Rule::Positive,
            )?;
            check(
                Field::Drive { name: "damping" },
                d.damping,
                Rule::NonNegative,
            )?;
        }
        if d.mode != DriveMode::Dynamometer && self.load_coupling.is_none() {
            return Err(SpecError::invalid(
                Field::Drive { name: "mode" },
                d.mode.code() as f64,
                "the torque- and speed-driven modes need a load node (load_coupling.node)",
            ));
        }
        if let Some(g) = &self.gear_pair {
            let at = |name| Field::GearPair { name };
            check_node(at("gear1_node"), g.gear1_node)?;
            check_node(at("gear2_node"), g.gear2_node)?;
            if self.shafts.len() != 2 {
                return Err(SpecError::ShaftCount(self.shafts.len()));
            }
            if self.shaft_of_node(g.gear1_node) != Some(0) {
                return Err(SpecError::invalid(
                    at("gear1_node"),
                    g.gear1_node as f64,
                    "gear 1 must sit on shaft 1",
                ));
            }
            if self.shaft_of_node(g.gear2_node) != Some(1) {
                return Err(SpecError::invalid(
                    at("gear2_node"),
                    g.gear2_node as f64,
                    "gear 2 must sit on shaft 2",
                ));
            }
            g.validate()?;
        }
        for s in 0..self.shafts.len() {
            let ratio = self.speed_ratio(s);
            if !ratio.is_finite() {
                return Err(SpecError::invalid(
                    Field::SpeedRatio { shaft: s },
                    ratio,
                    "needed (finite) when shaft 2 has no gear pair",
                ));
            }
        }
        Ok(())
    }
}

fn validate_shaft(shaft: usize, spec: &ShaftSpec) -> Result<(), SpecError> {
    let m = &spec.material;
    let material = |name| Field::Material { shaft, name };
    check(material("E"), m.youngs_modulus, Rule::Positive)?;
    check(material("rho"), m.rho, Rule::Positive)?;
    check(material("yield_strength"), m.yield_strength, Rule::Positive)?;
    check(
        material("tensile_strength"),
        m.tensile_strength,
        Rule::Positive,
    )?;
    check(
        material("endurance_limit"),
        m.endurance_limit,
        Rule::Positive,
    )?;
    if m.endurance_limit > m.tensile_strength {
        return Err(SpecError::invalid(
            material("endurance_limit"),
            m.endurance_limit,
            "must not exceed tensile_strength",
        ));
    }
    if !(m.nu > -1.0 && m.nu < 0.5) {
        return Err(SpecError::invalid(
            material("nu"),
            m.nu,
            "must lie in (-1, 0.5)",
        ));
    }
    if spec.elements.is_empty() {
        return Err(SpecError::invalid(
            Field::Elements { shaft },
            0.0,
            "a shaft needs at least one element",
        ));
    }
    for (element, el) in spec.elements.iter().enumerate() {
        let at = |name| Field::Element {
            shaft,
            element,
            name,
        };
        check(at("length"), el.length, Rule::Positive)?;
        check(at("outer_radius"), el.outer_radius, Rule::Positive)?;
        check(at("inner_radius"), el.inner_radius, Rule::NonNegative)?;
        if el.inner_radius >= el.outer_radius {
            return Err(SpecError::invalid(
                at("inner_radius"),
                el.inner_radius,
                "must be smaller than outer_radius",
            ));
        }
    }
    if let Some(r) = spec.speed_ratio {
        check(Field::SpeedRatio { shaft }, r, Rule::Finite)?;
    }
    Ok(())
}

/// `field` = `v` checked against `rule`.
fn check(field: Field, v: f64, rule: Rule) -> Result<(), SpecError> {
    rule.check(v)
        .map(drop)
        .map_err(|reason| SpecError::invalid(field, v, reason))
}
