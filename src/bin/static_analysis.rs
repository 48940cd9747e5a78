//! Static analysis and undamped critical speed map of the paper case (RotorSpec::paper(),
//! 126 N·m, mean mesh; docs/model.md#static-analysis), for the plots of
//! `fmu_scripts/hgr/static_plots.py`. Usage: `static_analysis [out_dir]` (default
//! `out/rotordynamics`). Writes, SI units unless the column says rpm:
//! * `static_diagrams.csv`: both ends of every element (a node appears once per face),
//!   deflections, slopes and the resultants on the +x face;
//! * `bearing_reactions.csv`: each support's force and moment on the shaft, and the tooth
//!   force on each gear;
//! * `ucs_map.csv`: the lowest 8 lateral synchronous critical speeds at 61 isotropic
//!   bearing stiffnesses from 1e5 to 1e11 N/m;
//! * `critical_speeds_actual.csv`: the synchronous critical speeds (all kinds) with the
//!   paper's bearings (k_yy = 2e8, k_zz = 4e8 N/m).

use std::fmt::Write as _;

use helical_gear_rotor::analysis::critical_map::{
    critical_speed_map, log_range, synchronous_critical_speeds,
};
use helical_gear_rotor::analysis::statics::{StaticLoads, Support, static_analysis};
use helical_gear_rotor::{RotorModel, RotorSpec};

const TORQUE: f64 = 126.0;

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/rotordynamics".into());
    std::fs::create_dir_all(&dir).expect("create the output directory");
    let spec = RotorSpec::paper();
    let model = RotorModel::new(&spec).expect("paper case");
    let loads = StaticLoads {
        torque: TORQUE,
        nodal: vec![],
    };
    let st = static_analysis(&model, &loads).expect("static analysis");

    let mut csv = String::from(
        "shaft,element,node,station,x_m,y_m,z_m,slope_y_rad,slope_z_rad,N_N,V_y_N,V_z_N,M_y_Nm,M_z_Nm,T_Nm\n",
    );
    for e in &st.ends {
        let n = st.nodes.iter().find(|n| n.node == e.node).expect("node");
        let r = e.resultants;
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
            e.shaft + 1,
            e.element + 1,
            e.node,
            e.station,
            e.x,
            n.q[1],
            n.q[2],
            n.slope_y(),
            n.slope_z(),
            r.n,
            r.vy,
            r.vz,
            r.my,
            r.mz,
            r.t
        );
    }
    write(&dir, "static_diagrams.csv", &csv);

    let mut csv = String::from("item,shaft,node,F_x_N,F_y_N,F_z_N,M_x_Nm,M_y_Nm,M_z_Nm\n");
    let shaft = |node| spec.shaft_of_node(node).unwrap_or(0) + 1;
    let rows = st
        .reactions
        .iter()
        .map(|r| {
            let name = match r.support {
                Support::Bearing(i) => format!("bearing {}", i + 1),
                Support::AxialStop(i) => format!("axial stop {}", i + 1),
                Support::LoadCoupling => "load coupling".into(),
                Support::DriveCoupling => "drive coupling".into(),
            };
            (name, r.node, r.force)
        })
        .chain(
            st.tooth_forces
                .iter()
                .map(|t| (format!("tooth force on gear {}", t.gear), t.node, t.force)),
        );
    for (name, node, f) in rows {
        let _ = writeln!(
            csv,
            "{name},{},{node},{},{},{},{},{},{}",
            shaft(node),
            f[0],
            f[1],
            f[2],
            f[3],
            f[4],
            f[5]
        );
    }
    write(&dir, "bearing_reactions.csv", &csv);

    let stiffnesses = log_range(1e5, 1e11, 61);
    let map = critical_speed_map(&spec, &stiffnesses, 8).expect("critical speed map");
    let mut csv = String::from("k_b_N_per_m,mode,speed_rpm,whirl\n");
    for p in &map {
        for (i, c) in p.speeds.iter().enumerate() {
            let w = c.whirl.map_or("-".to_string(), |w| format!("{w:?}"));
            let _ = writeln!(
                csv,
                "{:e},{},{},{w}",
                p.bearing_stiffness,
                i + 1,
                c.speed_rpm
            );
        }
    }
    write(&dir, "ucs_map.csv", &csv);

    let km = model.mean_mesh_stiffness();
    let actual = synchronous_critical_speeds(&model, Some(km.as_ref())).expect("critical speeds");
    let mut csv = String::from("mode,speed_rpm,kind,whirl,node\n");
    for (i, c) in actual.iter().take(16).enumerate() {
        let w = c.whirl.map_or("-".to_string(), |w| format!("{w:?}"));
        let _ = writeln!(csv, "{},{},{:?},{w},{}", i + 1, c.speed_rpm, c.kind, c.node);
    }
    write(&dir, "critical_speeds_actual.csv", &csv);
}

fn write(dir: &str, name: &str, text: &str) {
    let path = std::path::Path::new(dir).join(name);
    std::fs::write(&path, text).unwrap_or_else(|e| panic!("write {}: {e}", path.display()));
    println!("wrote {}", path.display());
}
