//! The one map from the rotor FMU's computed variables (outputs and calculated parameters
//! of `modelDescription/modelDescription.xml`) to the model's quantities. `RotorFmu::real`
//! matches on [`Quantity`] exhaustively, so a new quantity without its arm does not
//! compile; a test checks that every computed Real of the XML has a quantity, under its
//! own name, so a new variable without one fails naming it.

use super::variables::*;

/// A strength criterion's maximum over both shafts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Criterion {
    VonMises,
    TwinShear,
    Unified,
    Tresca,
}

/// What a computed Real variable reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Quantity {
    /// Displacement `dof` (node order, [`crate::dof`]) of gear `gear` (0, 1) [m, rad];
    /// its first derivative is the velocity.
    Gear {
        gear: usize,
        dof: usize,
    },
    /// Force of bearing `bearing` (spec order) along y (`axis` 0) or z (1) \[N\].
    BearingForce {
        bearing: usize,
        axis: usize,
    },
    MeshStiffness,
    MeshForce,
    TransmissionError,
    OutputTorque,
    /// Speeds of the drive and the load node [rpm], torque at the drive node \[N·m\].
    DriveSpeed,
    LoadSpeed,
    DriveTorque,
    Stress(Criterion),
    SafetyFactor,
    /// `stress.fatigue_safety`: the lowest Goodman fatigue safety \[-\].
    FatigueSafety,
    /// `gear.contact_stress` \[Pa\] and `gear.contact_safety` \[-\] (ISO 6336-2).
    ContactStress,
    ContactSafety,
    /// `gear1.root_stress`, `gear2.root_stress` \[Pa\] and `gear1.bending_safety`,
    /// `gear2.bending_safety` \[-\] of gear `0` or `1` (ISO 6336-3).
    /// `mesh.contact` \[-\].
    MeshContact,
    RootStress(usize),
    BendingSafety(usize),
    /// `mesh.force_peak` \[N\] and `gear.dynamic_factor` \[-\].
    MeshForcePeak,
    DynamicFactor,
    // Calculated parameters.
    MeshFrequency,
    ContactRatio,
    OverlapRatio,
    StiffnessMean,
    /// Natural frequency `k` (0-based) of `modal.f1` … `modal.f10`.
    NaturalFrequency(usize),
    /// Damping ratio `k` (0-based) of `modal.zeta1` … `modal.zeta10`.
    DampingRatio(usize),
}

/// Number of `modal.f*` calculated parameters.
pub(super) const MODAL_COUNT: usize = 10;

/// The quantity of value reference `vr`, if it is a computed Real of the FMU.
pub(super) fn quantity(vr: u32) -> Option<Quantity> {
    let offset = |first: u32| (vr - first) as usize;
    Some(match vr {
        VR_GEAR1_X..=VR_GEAR1_THETA_Z => Quantity::Gear {
            gear: 0,
            dof: offset(VR_GEAR1_X),
        },
        VR_GEAR2_X..=VR_GEAR2_THETA_Z => Quantity::Gear {
            gear: 1,
            dof: offset(VR_GEAR2_X),
        },
        VR_BEARING1_FY..=VR_BEARING4_FZ => Quantity::BearingForce {
            bearing: offset(VR_BEARING1_FY) / 2,
            axis: offset(VR_BEARING1_FY) % 2,
        },
        VR_MESH_STIFFNESS => Quantity::MeshStiffness,
        VR_MESH_FORCE => Quantity::MeshForce,
        VR_MESH_DTE => Quantity::TransmissionError,
        VR_OUTPUT_TORQUE => Quantity::OutputTorque,
        VR_DRIVE_SPEED => Quantity::DriveSpeed,
        VR_LOAD_SPEED => Quantity::LoadSpeed,
        VR_DRIVE_TORQUE => Quantity::DriveTorque,
        VR_STRESS_VON_MISES_MAX => Quantity::Stress(Criterion::VonMises),
        VR_STRESS_TWIN_SHEAR_MAX => Quantity::Stress(Criterion::TwinShear),
        VR_STRESS_UNIFIED_MAX => Quantity::Stress(Criterion::Unified),
        VR_STRESS_TRESCA_MAX => Quantity::Stress(Criterion::Tresca),
        VR_STRESS_SAFETY_FACTOR => Quantity::SafetyFactor,
        VR_STRESS_FATIGUE_SAFETY => Quantity::FatigueSafety,
        VR_GEAR_CONTACT_STRESS => Quantity::ContactStress,
        VR_GEAR_CONTACT_SAFETY => Quantity::ContactSafety,
        VR_MESH_CONTACT => Quantity::MeshContact,
        VR_GEAR1_ROOT_STRESS => Quantity::RootStress(0),
        VR_GEAR2_ROOT_STRESS => Quantity::RootStress(1),
        VR_GEAR1_BENDING_SAFETY => Quantity::BendingSafety(0),
        VR_GEAR2_BENDING_SAFETY => Quantity::BendingSafety(1),
        VR_MESH_FORCE_PEAK => Quantity::MeshForcePeak,
        VR_GEAR_DYNAMIC_FACTOR => Quantity::DynamicFactor,
        VR_MESH_FREQUENCY => Quantity::MeshFrequency,
        VR_MESH_CONTACT_RATIO => Quantity::ContactRatio,
        VR_MESH_OVERLAP_RATIO => Quantity::OverlapRatio,
        VR_MESH_STIFFNESS_MEAN => Quantity::StiffnessMean,
        VR_MODAL_F1..=VR_MODAL_F10 => Quantity::NaturalFrequency(offset(VR_MODAL_F1)),
        VR_MODAL_ZETA1..=VR_MODAL_ZETA10 => Quantity::DampingRatio(offset(VR_MODAL_ZETA1)),
        _ => return None,
    })
}

/// The variable name of a quantity (as the modelDescription spells it).
#[cfg(test)]
fn name(q: Quantity) -> String {
    const DOF: [&str; crate::dof::NODE_DOF] = ["x", "y", "z", "theta_x", "theta_y", "theta_z"];
    match q {
        Quantity::Gear { gear, dof } => format!("gear{}.{}", gear + 1, DOF[dof]),
        Quantity::BearingForce { bearing, axis } => {
            format!("bearing{}.F{}", bearing + 1, ["y", "z"][axis])
        }
        Quantity::MeshStiffness => "mesh.stiffness".into(),
        Quantity::MeshForce => "mesh.force".into(),
        Quantity::TransmissionError => "mesh.dte".into(),
        Quantity::OutputTorque => "output_torque".into(),
        Quantity::DriveSpeed => "drive.speed".into(),
        Quantity::LoadSpeed => "load.speed".into(),
        Quantity::DriveTorque => "drive.torque".into(),
        Quantity::Stress(c) => format!(
            "stress.{}_max",
            match c {
                Criterion::VonMises => "von_mises",
                Criterion::TwinShear => "twin_shear",
                Criterion::Unified => "unified",
                Criterion::Tresca => "tresca",
            }
        ),
        Quantity::SafetyFactor => "stress.safety_factor".into(),
        Quantity::FatigueSafety => "stress.fatigue_safety".into(),
        Quantity::ContactStress => "gear.contact_stress".into(),
        Quantity::ContactSafety => "gear.contact_safety".into(),
        Quantity::MeshContact => "mesh.contact".into(),
        Quantity::RootStress(gear) => format!("gear{}.root_stress", gear + 1),
        Quantity::BendingSafety(gear) => format!("gear{}.bending_safety", gear + 1),
        Quantity::MeshForcePeak => "mesh.force_peak".into(),
        Quantity::DynamicFactor => "gear.dynamic_factor".into(),
        Quantity::MeshFrequency => "mesh.frequency".into(),
        Quantity::ContactRatio => "mesh.contact_ratio".into(),
        Quantity::OverlapRatio => "mesh.overlap_ratio".into(),
        Quantity::StiffnessMean => "mesh.stiffness_mean".into(),
        Quantity::NaturalFrequency(k) => format!("modal.f{}", k + 1),
        Quantity::DampingRatio(k) => format!("modal.zeta{}", k + 1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Bearings with force outputs.
    const BEARINGS: usize = 4;

    #[test]
    fn every_computed_real_has_its_quantity_under_its_name() {
        let mut seen = Vec::new();
        for v in VARIABLES.iter().filter(|v| v.is_computed()) {
            assert_eq!(
                v.ty,
                VarType::Real,
                "{}: the layer computes Reals only",
                v.name
            );
            let q = quantity(v.vr).unwrap_or_else(|| {
                panic!(
                    "modelDescription.xml: {} (vr {}) has no quantity in src/rotor_fmu/outputs.rs",
                    v.name, v.vr
                )
            });
            assert_eq!(name(q), v.name, "vr {} maps to another quantity", v.vr);
            assert!(!seen.contains(&q), "{} maps to a quantity twice", v.name);
            seen.push(q);
        }
        let bearings = seen
            .iter()
            .filter(|q| matches!(q, Quantity::BearingForce { .. }))
            .count();
        assert_eq!(bearings, 2 * BEARINGS);
        let modal = seen
            .iter()
            .filter(|q| matches!(q, Quantity::NaturalFrequency(_)))
            .count();
        assert_eq!(modal, MODAL_COUNT);
    }

    #[test]
    fn parameters_and_inputs_have_no_quantity() {
        for v in VARIABLES.iter().filter(|v| v.is_known()) {
            assert_eq!(quantity(v.vr), None, "{}", v.name);
        }
    }
}
