//! Host tools for FMUs built on `fmi-export`, never linked into an FMU's binary: the
//! packager ([`package`]), the FMI 2.0 → 3.0 modelDescription translator
//! ([`fmi3_model_description`]), the variable documentation ([`docs`]) and the GUID rewrite
//! ([`rewrite_guid`]). Each reads the FMU's own modelDescription.xml through `fmi-build`, so
//! the archive, the docs and the binary (whose table `fmi-build` generated from the same
//! file) agree. The `fmi-tools` command (`src/main.rs`) runs them; tests call them as a
//! library.

pub mod docs;
pub mod fmi3_model_description;
pub mod package;

use fmi_build::{ModelDescription, guid};
use std::path::Path;

/// The modelDescription.xml of the FMU package at `root`.
pub fn model_description_path(root: &Path) -> std::path::PathBuf {
    root.join("modelDescription/modelDescription.xml")
}

/// Rewrites the guid attribute of `root`'s modelDescription.xml to the content hash of the
/// rest of the file; what it did, as a line.
pub fn rewrite_guid(root: &Path) -> Result<String, String> {
    let path = model_description_path(root);
    let xml = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let updated = guid::with_computed_guid(&xml)
        .ok_or_else(|| format!("{} has no guid attribute", path.display()))?;
    let new = guid::computed_guid(&xml);
    if updated == xml {
        return Ok(format!("{}: guid is up to date: {new}", path.display()));
    }
    std::fs::write(&path, updated).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(format!(
        "{}: guid set to {new} (was {:?})",
        path.display(),
        guid::written_guid(&xml).unwrap_or("")
    ))
}

/// The Markdown variable reference of the FMU package at `root`: its table after the
/// introduction `root/modelDescription/variables_intro.md` (how the file is made, units).
pub fn variables_markdown(root: &Path) -> Result<String, String> {
    let md = ModelDescription::read(&model_description_path(root))?;
    let intro_path = root.join("modelDescription/variables_intro.md");
    let intro = std::fs::read_to_string(&intro_path)
        .map_err(|e| format!("cannot read {}: {e}", intro_path.display()))?;
    Ok(docs::markdown(&md, intro.trim_end()))
}
