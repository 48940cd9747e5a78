//! Damped modes, mode shapes, the damped Campbell diagram and the API 684 separation
//! margins of the paper case (mean mesh, the time step's damping; AF = 1/(2ζ) of the damped
//! mode at each critical speed, lateral modes judged), as CSV files for
//! `fmu_scripts/rotordynamics.py`. Usage: `rotor_modes [out_dir] [operating_rpm]`
//! (default `out/rotordynamics`, 10,000 rpm).

use std::f64::consts::PI;
use std::fmt::Write as _;

use faer::c64;
use helical_gear_rotor::analysis::api684::{amplification_factor, separation};
use helical_gear_rotor::analysis::modal::{ModeKind, SpeedMode, critical_speeds};
use helical_gear_rotor::dof::{NODE_DOF, THETA_X, Y, Z};
use helical_gear_rotor::{RotorSpec, Simulation, SimulationOptions};

const RPM: f64 = PI / 30.0;
/// Modes in the tables and the Campbell diagram; mode shapes written.
const MODES: usize = 16;
const SHAPES: usize = 8;

fn whirl(m: &SpeedMode) -> String {
    m.whirl.map_or("-".into(), |w| format!("{w:?}"))
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = args.first().map_or("out/rotordynamics", String::as_str);
    let operating: f64 = args.get(1).map_or(10_000.0, |a| a.parse().expect("rpm"));
    std::fs::create_dir_all(out).expect("create the output directory");
    let spec = RotorSpec::paper();
    let sim = Simulation::new(&spec, SimulationOptions::default(), 126.0, operating * RPM)
        .expect("paper case");
    let write = |name: &str, text: String| {
        std::fs::write(format!("{out}/{name}"), text).expect("write a CSV");
    };

    // The damped modes at the operating speed.
    let modes = sim.damped_modes(operating * RPM).expect("damped modes");
    let mut csv = String::from("mode,frequency_hz,damping_ratio,log_decrement,kind,whirl,node\n");
    for (i, m) in modes.iter().take(MODES).enumerate() {
        let _ = writeln!(
            csv,
            "{},{},{},{},{:?},{},{}",
            i + 1,
            m.frequency_hz,
            m.damping_ratio,
            m.log_decrement(),
            m.kind,
            whirl(m),
            m.node
        );
    }
    write("damped_modes.csv", csv);

    // Mode shapes along both shafts: y, z and θx of each node, the phase turned so that
    // the largest lateral amplitude is real and 1.
    let mut csv = String::from("mode,shaft,node,x_m,y_re,y_im,z_re,z_im,theta_x_abs\n");
    for (i, m) in modes.iter().take(SHAPES).enumerate() {
        let lateral = |k: usize| m.shape[k];
        let peak = (0..m.shape.len())
            .filter(|k| matches!(k % NODE_DOF, Y | Z))
            .map(lateral)
            .max_by(|a, b| a.norm().total_cmp(&b.norm()))
            .unwrap_or(c64::new(1.0, 0.0));
        let scale = c64::new(1.0, 0.0) / peak;
        for s in 0..spec.shafts.len() {
            let mut x = 0.0;
            for (j, node) in spec.shaft_nodes(s).enumerate() {
                if j > 0 {
                    x += spec.shafts[s].elements[j - 1].length;
                }
                let at = |a: usize| m.shape[(node - 1) * NODE_DOF + a] * scale;
                let (y, z) = (at(Y), at(Z));
                let _ = writeln!(
                    csv,
                    "{},{},{node},{x},{},{},{},{},{}",
                    i + 1,
                    s + 1,
                    y.re,
                    y.im,
                    z.re,
                    z.im,
                    at(THETA_X).norm()
                );
            }
        }
    }
    write("mode_shapes.csv", csv);

    // The damped Campbell diagram.
    let mut csv =
        String::from("speed_rpm,mode,frequency_hz,damping_ratio,log_decrement,kind,whirl\n");
    for k in 0..25 {
        let rpm = 12_000.0 * k as f64 / 24.0;
        for (i, m) in sim
            .damped_modes(rpm * RPM)
            .expect("damped modes")
            .iter()
            .take(MODES)
            .enumerate()
        {
            let _ = writeln!(
                csv,
                "{rpm},{},{},{},{},{:?},{}",
                i + 1,
                m.frequency_hz,
                m.damping_ratio,
                m.log_decrement(),
                m.kind,
                whirl(m)
            );
        }
    }
    write("campbell_damped.csv", csv);

    // API 684: the 1X and mesh-order (z1 X) critical speeds up to 12,000 rpm, each with
    // the damping ratio of the damped mode nearest its frequency there, AF = 1/(2ζ).
    let model = sim.model();
    let km = model.mean_mesh_stiffness();
    let z1 = model.mesh.as_ref().map_or(1.0, |m| m.z1);
    let mut csv = String::from(
        "excitation,critical_rpm,frequency_hz,kind,whirl,damping_ratio,amplification,\
         position,margin_pct,required_pct,pass\n",
    );
    for (name, order) in [("1X", 1.0), ("mesh", z1)] {
        let found = critical_speeds(model, Some(km.as_ref()), (12.0, 12_000.0), order, 16, 49)
            .expect("critical speeds");
        for c in found {
            let damped = sim.damped_modes(c.speed_rpm * RPM).expect("damped modes");
            let nearest = damped
                .iter()
                .min_by(|a, b| {
                    (a.frequency_hz - c.frequency_hz)
                        .abs()
                        .total_cmp(&(b.frequency_hz - c.frequency_hz).abs())
                })
                .expect("a mode");
            let af = amplification_factor(nearest.damping_ratio);
            let s = separation(c.speed_rpm, af, (operating, operating));
            let w = c.whirl.map_or("-".to_string(), |w| format!("{w:?}"));
            let required = s.required.map_or("-".to_string(), |r| format!("{r:.2}"));
            // API 684's margins are for lateral modes; torsional and axial ones are listed.
            let pass = if c.kind == ModeKind::Lateral {
                s.pass.to_string()
            } else {
                "n/a".to_string()
            };
            let _ = writeln!(
                csv,
                "{name},{:.1},{:.3},{:?},{w},{},{:.2},{:?},{:.2},{required},{}",
                c.speed_rpm,
                c.frequency_hz,
                c.kind,
                nearest.damping_ratio,
                af,
                s.position,
                s.margin,
                pass
            );
        }
    }
    write("api684.csv", csv);
}
