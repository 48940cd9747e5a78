//! The library's physics against independent references, one binary: each module one
//! concept (an element, an analysis, a solver path), each check against a closed form, a
//! conservation law, a symmetry, a published value or a second method (docs/testing.md).
//! `backlash` and `tooth_strength` also read the same quantities through the FMU's C ABI
//! (`support`).

#[path = "../support/mod.rs"]
mod support;

mod backlash;
mod circumference;
mod damped_modes;
mod drive_modes;
mod eccentric_mass;
mod energy_balance;
mod gear_geometry;
mod gear_mesh;
mod harmonic;
mod mesh_stiffness;
mod modal;
mod modal_reduction;
mod rayleigh;
mod section_stress;
mod shaft_stress;
mod simulation;
mod spec;
mod statics;
mod stepped_hollow;
mod strength;
mod timoshenko;
mod tooth_strength;
mod validity;
