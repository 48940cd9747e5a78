//! Steady-state harmonic response of the paper's case (`structure::harmonic`, docs/model.md#harmonic-response):
//! unbalance response of the gear nodes over 0–12,000 rpm, the deflected shape at 10,000 rpm,
//! the FRF drive torque → gear 1 at 10,000 rpm and the response to a unit transmission error.
//!
//!     cargo run --release --bin harmonic_response [OUT_DIR]     (default out/rotordynamics)
//!
//! Damping: the simulation's default (λ = 0.02, automatic band at each speed). Phases in
//! radians of Re(X e^{iωt}), t = 0 at driver angle 0; amplitudes in m (rad for θx).

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::analysis::harmonic::{HarmonicDamping, HarmonicModel};
use helical_gear_rotor::dof::{self, global_dof};

const RPM: f64 = PI / 30.0;
const MAX_RPM: f64 = 12_000.0;
const SPEEDS: usize = 481;
const FRF_RPM: f64 = 10_000.0;
const FRF_MAX_HZ: f64 = 3_500.0;
const FRF_POINTS: usize = 3_501;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "out/rotordynamics".into()),
    );
    std::fs::create_dir_all(&dir)?;
    let spec = RotorSpec::paper();
    let h = HarmonicModel::new(&spec, HarmonicDamping::default())?;
    let gear_pair = spec
        .gear_pair
        .as_ref()
        .ok_or("the paper's case has a gear pair")?;
    let gears = [gear_pair.gear1_node, gear_pair.gear2_node];
    let speeds: Vec<f64> = (0..SPEEDS)
        .map(|i| MAX_RPM * i as f64 / (SPEEDS - 1) as f64)
        .collect();

    let mut csv = String::from(
        "speed_rpm,excitation,node,amp_y,phase_y,amp_z,phase_z,forward,backward,major\n",
    );
    for &rpm in &speeds {
        for u in h.unbalance_response(rpm * RPM)? {
            for &node in &gears {
                let o = u.response.orbit(&h, node);
                writeln!(
                    csv,
                    "{rpm},gear{},{node},{:e},{},{:e},{},{:e},{:e},{:e}",
                    u.index + 1,
                    o.amplitude_y(),
                    o.phase_y(),
                    o.amplitude_z(),
                    o.phase_z(),
                    o.forward(),
                    o.backward(),
                    o.major()
                )?;
            }
        }
    }
    std::fs::write(dir.join("unbalance_response.csv"), csv)?;

    // Axial position of each node along its shaft [m].
    let mut position = vec![0.0; spec.node_count() + 1];
    for (s, shaft) in spec.shafts.iter().enumerate() {
        let first = *spec.shaft_nodes(s).start();
        for (e, el) in shaft.elements.iter().enumerate() {
            position[first + e + 1] = position[first + e] + el.length;
        }
    }
    let mut csv =
        String::from("speed_rpm,excitation,node,shaft,x,re_y,im_y,re_z,im_z,amp_y,amp_z\n");
    for u in h.unbalance_response(FRF_RPM * RPM)? {
        for (node, y, z) in u.response.shape() {
            let shaft = spec.shaft_of_node(node).unwrap_or(0) + 1;
            writeln!(
                csv,
                "{FRF_RPM},gear{},{node},{shaft},{},{:e},{:e},{:e},{:e},{:e},{:e}",
                u.index + 1,
                position[node],
                y.re,
                y.im,
                z.re,
                z.im,
                y.norm(),
                z.norm()
            )?;
        }
    }
    std::fs::write(dir.join("deflected_shape.csv"), csv)?;

    let input = global_dof(spec.drive_node, dof::THETA_X);
    let outputs = [
        ("gear1_y", global_dof(gears[0], dof::Y)),
        ("gear1_z", global_dof(gears[0], dof::Z)),
        ("gear1_thx", global_dof(gears[0], dof::THETA_X)),
    ];
    let mut csv = String::from("frequency_hz");
    for (name, _) in outputs {
        write!(csv, ",amp_{name},phase_{name}")?;
    }
    csv.push('\n');
    for i in 0..FRF_POINTS {
        let f = FRF_MAX_HZ * i as f64 / (FRF_POINTS - 1) as f64;
        let r = h.frf(FRF_RPM * RPM, 2.0 * PI * f, input)?;
        write!(csv, "{f}")?;
        for (_, d) in outputs {
            write!(csv, ",{:e},{}", r.q[d].norm(), r.q[d].arg())?;
        }
        csv.push('\n');
    }
    std::fs::write(dir.join("frf.csv"), csv)?;

    let mut csv = String::from(
        "speed_rpm,mesh_frequency_hz,force_amp,force_phase,gear1_y_amp,gear1_z_amp,gear2_y_amp,gear2_z_amp\n",
    );
    for &rpm in &speeds {
        let Some(m) = h.mesh_response(rpm * RPM)? else {
            break;
        };
        let q = &m.response.q;
        writeln!(
            csv,
            "{rpm},{},{:e},{},{:e},{:e},{:e},{:e}",
            m.response.frequency / (2.0 * PI),
            m.force.norm(),
            m.force.arg(),
            q[global_dof(gears[0], dof::Y)].norm(),
            q[global_dof(gears[0], dof::Z)].norm(),
            q[global_dof(gears[1], dof::Y)].norm(),
            q[global_dof(gears[1], dof::Z)].norm()
        )?;
    }
    std::fs::write(dir.join("mesh_response.csv"), csv)?;
    println!("wrote {}", dir.display());
    Ok(())
}
