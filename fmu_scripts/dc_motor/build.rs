//! Generates `$OUT_DIR/model_description.rs` (variable table, `VR_*` constants, GUID,
//! `MODEL_INFO`) from `modelDescription/modelDescription.xml` with `fmi-build`.

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    fmi_build::generate("modelDescription/modelDescription.xml");
}
