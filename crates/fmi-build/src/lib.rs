//! The build-time part of an FMU on `fmi-export`: its modelDescription.xml, the one source
//! of the variable table, read and checked ([`ModelDescription`]), the Rust table the
//! runtime reads written from it ([`codegen`]), and the GUID as a content hash of the file
//! ([`guid`]). Each FMU's `build.rs` calls [`generate`]; the host tools (`fmi-tools`) read
//! the same [`ModelDescription`], so the binary, the archive and the docs cannot disagree.

pub mod codegen;
pub mod guid;
pub mod model_description;

pub use model_description::{ModelDescription, Start, Variable};

/// For an FMU's build script: reads the modelDescription at `xml_path` (relative to the
/// package root, the build script's working directory) and writes
/// `$OUT_DIR/model_description.rs`, to be `include!`d by the FMU's variables module. The
/// source XML is never rewritten: a stale guid is a cargo warning naming the command that
/// fixes it (the drift test and the packager fail on it). Panics, failing the build, on a
/// file the runtime could not serve.
pub fn generate(xml_path: &str) {
    println!("cargo::rerun-if-changed={xml_path}");
    let md =
        ModelDescription::read(std::path::Path::new(xml_path)).unwrap_or_else(|e| panic!("{e}"));
    if !md.guid_is_current() {
        println!(
            "cargo::warning={xml_path}: guid {:?} is stale (content hash is {}); {}",
            md.written_guid,
            md.guid,
            guid::REGENERATE_HINT
        );
    }
    let out_dir = std::env::var("OUT_DIR").expect("OUT_DIR");
    std::fs::write(
        format!("{out_dir}/model_description.rs"),
        codegen::rust_table(&md, xml_path),
    )
    .expect("write generated file");
}
