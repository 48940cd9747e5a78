//! The helical gear pair's physics: mesh stiffness, the mesh coupling between the two gear
//! nodes, backlash, the eccentric masses on the gears, and the tooth strength (contact and
//! root stress). Its data (the tooth geometry of ISO 21771, the mesh model) are the
//! specification's (`crate::spec`).

pub mod backlash;
pub mod eccentric_mass;
pub mod mesh;
pub mod mesh_stiffness;
pub mod root_stress;
pub mod tooth_strength;
