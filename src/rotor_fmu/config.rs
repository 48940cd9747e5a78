//! `model.config`: a JSON [`RotorSpec`] replacing the geometry the parameters would build
//! (the library's format, e.g. `resources/paper_case.json`). A relative path resolves
//! against the FMU's `resources/` directory, an absolute path is used as is. The file
//! **overrides** `shaft.*`, `material.*` (the safety factor then uses the lowest
//! `yield_strength` of the file's shafts, the fatigue safety each shaft's own
//! `endurance_limit` and `tensile_strength`), `bearing.*`, `gear1.*`, `gear2.*`, `gear.*`,
//! `mesh.model`, `unbalance1.*`, `unbalance2.*` and `load.*` (those parameters are then
//! neither used nor validated). Still used: `input_torque`, `input_speed`,
//! `unbalance.model`, `unbalance.paper_faithful`, `damping.*`, `solver.*`, `newmark.*`,
//! `ust.*`, and the tooth-strength parameters `gear.contact_limit`, `gear.bending_limit`,
//! `gear.application_factor`, `gear.face_load_factor`, `gear.transverse_load_factor`.

use std::path::{Path, PathBuf};

use super::params::bad;
use crate::spec::RotorSpec;

/// Largest `model.config` file read \[bytes\].
pub const MAX_CONFIG_BYTES: u64 = 16 << 20;

/// Where `model.config` points: absolute as is, relative against the resources directory.
fn config_path(config: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
    let path = Path::new(config);
    if path.is_absolute() {
        return Ok(path.to_path_buf());
    }
    resources.map(|r| r.join(path)).ok_or_else(|| {
        bad(
            "model.config",
            format!("{config:?}"),
            "a relative path needs the FMU's resources directory, and the master gave no usable fmuResourceLocation",
        )
    })
}

/// The specification named by `model.config`.
pub(super) fn spec_from_config(
    config: &str,
    resources: Option<&Path>,
) -> Result<RotorSpec, String> {
    let path = config_path(config, resources)?;
    // Only a regular file of sensible size: not a directory, FIFO or /dev/zero.
    let meta = std::fs::metadata(&path).map_err(|e| {
        bad(
            "model.config",
            format!("{config:?}"),
            &format!("cannot read {}: {e}", path.display()),
        )
    })?;
    if !meta.is_file() || meta.len() > MAX_CONFIG_BYTES {
        return Err(bad(
            "model.config",
            format!("{config:?}"),
            &format!(
                "{} is not a regular file of at most {MAX_CONFIG_BYTES} bytes",
                path.display()
            ),
        ));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| {
        bad(
            "model.config",
            format!("{config:?}"),
            &format!("cannot read {}: {e}", path.display()),
        )
    })?;
    // serde's message carries the line and column of a malformed file.
    RotorSpec::from_json(&text).map_err(|e| {
        bad(
            "model.config",
            format!("{config:?}"),
            &format!("{}: {e}", path.display()),
        )
    })
}
