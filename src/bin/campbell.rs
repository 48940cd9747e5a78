//! Campbell data and critical speeds of the paper case (mean mesh coupling) over
//! 0–12,000 rpm: writes `out/campbell.csv` (speed, mode, frequency, kind, whirl) and
//! `out/critical_speeds.csv` (crossings with the 1X and mesh-frequency lines) for the
//! plotting script. Usage: `campbell [rpm_max] [speeds] [modes]`.

use std::fmt::Write as _;

use helical_gear_rotor::analysis::modal::{campbell, critical_speeds};
use helical_gear_rotor::{RotorModel, RotorSpec};

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("numeric arguments"))
        .collect();
    let rpm_max = args.first().copied().unwrap_or(12_000.0);
    let speeds = args.get(1).copied().unwrap_or(25.0) as usize;
    let count = args.get(2).copied().unwrap_or(24.0) as usize;
    let model = RotorModel::new(&RotorSpec::paper()).expect("paper case");
    let km = model.mean_mesh_stiffness();
    let z1 = model.mesh.as_ref().map_or(1.0, |m| m.z1);
    let grid: Vec<f64> = (0..speeds)
        .map(|k| rpm_max * k as f64 / (speeds - 1) as f64)
        .collect();
    let data = campbell(&model, &grid, count, Some(km.as_ref())).expect("modal analysis");
    let mut csv = String::from("speed_rpm,mode,frequency_hz,kind,whirl\n");
    for p in &data {
        for (i, (f, kind, whirl)) in p.modes.iter().enumerate() {
            let w = whirl.map_or("-".to_string(), |w| format!("{w:?}"));
            let _ = writeln!(csv, "{},{},{f},{kind:?},{w}", p.speed_rpm, i + 1);
        }
    }
    std::fs::create_dir_all("out").expect("create out/");
    std::fs::write("out/campbell.csv", csv).expect("write campbell.csv");
    let mut crit = String::from("excitation,speed_rpm,frequency_hz,kind,whirl\n");
    for (name, order) in [("1X", 1.0), ("mesh", z1)] {
        let found = critical_speeds(
            &model,
            Some(km.as_ref()),
            (rpm_max * 1e-3, rpm_max),
            order,
            count,
            speeds,
        )
        .expect("critical speeds");
        for c in found {
            let w = c.whirl.map_or("-".to_string(), |w| format!("{w:?}"));
            let _ = writeln!(
                crit,
                "{name},{:.1},{:.3},{:?},{w}",
                c.speed_rpm, c.frequency_hz, c.kind
            );
        }
    }
    print!("{crit}");
    std::fs::write("out/critical_speeds.csv", crit).expect("write critical_speeds.csv");
}
