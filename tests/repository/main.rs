//! The repository's own rules, one binary: the module and folder graph without cycles
//! (`module_graph`), the crate graph (`crate_graph`), the modelDescription as the one source of truth (`model_description`,
//! `model_description3`, `fmi3_translation`), the packager (`package`), the paper case as a
//! resource (`paper_case_resource`) and every path and anchor the docs name
//! (`references`).

mod crate_graph;
mod fmi3_translation;
mod model_description;
mod model_description3;
mod module_graph;
mod package;
mod paper_case_resource;
mod references;
