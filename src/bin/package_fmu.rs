//! `package-fmu`: writes `target/fmu/<modelIdentifier>.fmu` from the built cdylib (with
//! `--fmi3` the FMI 3.0 FMU `target/fmu/<modelIdentifier>-fmi3.fmu`).
//!
//! Usage: `package-fmu [--fmi3] [--lib PATH] [--out PATH] [--resource FILE]... [--binary PLATFORM=PATH]...`
//! Contents: `modelDescription.xml`; `binaries/linux64/<modelIdentifier>.so` (the renamed
//! `libhelical_gear_rotor.so`); `resources/` = every file of the repository's
//! `resources/` directory if it exists, plus each `--resource FILE`; and
//! `documentation/index.html`, generated from the variable table; with each `--binary`
//! (`win64=…dll`, `darwin64=…dylib`, …) the prebuilt binary of another platform.
//! Refuses to package when the XML's guid is stale (the binary would reject the XML).
//! The packager itself is `helical_gear_rotor::fmi::package`, shared with the DC motor FMU.

use helical_gear_rotor::fmi::package::{PackageSpec, run};
use helical_gear_rotor::rotor_fmu::variables::MODEL_INFO;
use std::path::Path;

const DESCRIPTION: &str = r#"<p>Helical-gear rotor–bearing dynamics: two parallel shafts of 6-DOF Timoshenko beam elements
(x axial, y, z lateral, θx torsion, θy, θz bending), a helical gear pair with time-varying mesh
stiffness, anisotropic bearings, axial stops, eccentric masses and a torsional load coupling,
integrated by Newmark's method with an internal step of at most 1/20 of the mesh period.
Inputs: drive torque and driver speed. Outputs: gear-node displacements, bearing forces, mesh
stiffness, force and dynamic transmission error, shaft stress maxima (von Mises, twin-shear,
unified strength theory, Tresca) and the safety factor. SI units, speeds in rpm. The FMU provides first derivatives of the gear displacement outputs.</p>"#;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    run(&PackageSpec {
        info: &MODEL_INFO,
        root,
        default_lib: &root.join("target/release/libhelical_gear_rotor.so"),
        default_out: &root.join(format!("target/fmu/{}.fmu", MODEL_INFO.model_identifier)),
        description_html: DESCRIPTION,
    });
}
