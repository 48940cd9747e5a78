//! `package-dc-motor`: writes `target/fmu/DcMotorPI.fmu` (of the main repository) from the
//! built cdylib, with the main package's packager (`helical_gear_rotor::fmi::package`);
//! with `--fmi3` the FMI 3.0 FMU `target/fmu/DcMotorPI-fmi3.fmu`.
//! Arguments as for `package-fmu`: `[--fmi3] [--lib PATH] [--out PATH] [--resource FILE]...
//! [--binary PLATFORM=PATH]...`;
//! `--update-guid` instead rewrites the modelDescription's guid to its content hash.

use dc_motor_pi::variables::MODEL_INFO;
use helical_gear_rotor::fmi::guid;
use helical_gear_rotor::fmi::package::{PackageSpec, run};
use std::path::Path;

const DESCRIPTION: &str = "<p>Separately excited DC motor: armature circuit L di/dt = u − R i − k_e ω, \
torque T = k_t i, rotor J dω/dt = T − T_load − b ω, with a PI speed controller on the armature \
voltage (limit ±U_max, anti-windup by conditional integration). Inputs: speed set-point [rpm] and \
load torque [N·m]. Outputs: torque, speed, current, voltage. RK4 with substeps of at most \
solver.dt.</p>";

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    if std::env::args().nth(1).as_deref() == Some("--update-guid") {
        let path = root.join("modelDescription/modelDescription.xml");
        let xml = std::fs::read_to_string(&path).expect("read modelDescription.xml");
        let new = guid::with_computed_guid(&xml).expect("modelDescription.xml has a guid");
        std::fs::write(&path, new).expect("write modelDescription.xml");
        println!("{}: guid {}", path.display(), guid::computed_guid(&xml));
        return;
    }
    let repo = root.join("../..");
    run(&PackageSpec {
        info: &MODEL_INFO,
        root,
        default_lib: &repo.join("target/dc_motor/release/libdc_motor_pi.so"),
        default_out: &repo.join(format!("target/fmu/{}.fmu", MODEL_INFO.model_identifier)),
        description_html: DESCRIPTION,
    });
}
