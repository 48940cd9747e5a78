//! The helical gear pair: tooth geometry, mesh stiffness, the mesh coupling between the two
//! gear nodes, the eccentric masses on the gears, and the tooth strength (contact and root
//! stress).

pub mod backlash;
pub mod eccentric_mass;
pub mod geometry;
pub mod mesh;
pub mod mesh_stiffness;
pub mod root_stress;
pub mod tooth_strength;
