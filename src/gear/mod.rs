//! The helical gear pair: tooth geometry, mesh stiffness, the mesh coupling between the two
//! gear nodes, and the eccentric masses on the gears.

pub mod eccentric_mass;
pub mod geometry;
pub mod mesh;
pub mod mesh_stiffness;
pub mod root_stress;
pub mod tooth_strength;
