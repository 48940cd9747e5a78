//! Generates `$OUT_DIR/model_description.rs` (the variable table, a `VR_*` constant per
//! variable, the log categories, the GUID) from `modelDescription/modelDescription.xml`, the
//! one source of truth, with `fmi-build`. The source XML is never rewritten: a stale guid
//! is a cargo warning, and the drift test and the packager fail, naming the command that
//! fixes it.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    fmi_build::generate("modelDescription/modelDescription.xml");
}
