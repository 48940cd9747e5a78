//! The rotordynamic analyses of the assembled model, in one place: undamped modes,
//! Campbell data and critical speeds ([`modal`]), damped complex modes with the time
//! step's damping ([`damped_modes`]), the steady-state harmonic response
//! ([`harmonic`]), static diagrams, reactions and tooth forces ([`statics`]), the
//! synchronous critical speed map ([`critical_map`]) and the API 684 separation margins
//! ([`api684`]). They use the structure, the gear mesh and the stress recovery; the time
//! simulation uses them (its natural frequencies and Rayleigh band, its damped modes).

pub mod api684;
pub mod critical_map;
pub mod damped_modes;
pub mod harmonic;
pub mod modal;
pub mod statics;
