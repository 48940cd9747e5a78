//! The paper case's structural summary: natural frequencies of each shaft alone and of both
//! shafts together (no mesh) at rest and at 10,000 rpm, with mode kinds and whirl.
//! Writes `out/summary.md` and prints it.

use std::fmt::Write as _;

use helical_gear_rotor::analysis::modal::{SpeedMode, rotor_modes_at_speed};
use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
use helical_gear_rotor::monitor::{Monitor, ToothRating};
use helical_gear_rotor::simulation::{Simulation, SimulationOptions};
use helical_gear_rotor::strength::shaft::{StressMaxima, StressOptions, stress_maxima};
use helical_gear_rotor::{RotorModel, RotorSpec};

const RPM: f64 = std::f64::consts::PI / 30.0;

fn stress_row(out: &mut String, name: &str, m: &StressMaxima, yield_strength: f64) {
    let mpa = |v: f64| v / 1e6;
    let _ = writeln!(
        out,
        "| {name} | {:.1} | {:.1} | {:.1} | {:.1} | {:.3} |",
        mpa(m.von_mises.value),
        mpa(m.tresca.value),
        mpa(m.twin_shear.value),
        mpa(m.unified.value),
        m.safety_factor(yield_strength)
    );
}

/// Static stress at standstill and the dynamic response at 10,000 rpm after `settle` s.
fn dynamic_summary(out: &mut String, spec: &RotorSpec) {
    let opts = StressOptions::default();
    let yield_strength = spec.shafts[0].material.yield_strength;
    let _ = writeln!(out, "\n### Stresses (maxima over both shafts) [MPa]\n");
    let _ = writeln!(
        out,
        "| case | von Mises | Tresca | twin-shear | UST (b = 0.5) | safety factor |\n|---|---|---|---|---|---|"
    );
    let standstill = SimulationOptions {
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let sim = Simulation::new(spec, standstill, 126.0, 0.0).expect("simulation");
    let q = sim.static_solution(126.0).expect("static solution");
    let m = stress_maxima(sim.model(), &q, &opts).expect("stress");
    stress_row(out, "126 N·m static, mean mesh", &m, yield_strength);
    let sim = Simulation::new(spec, SimulationOptions::default(), 126.0, 10_000.0 * RPM)
        .expect("simulation");
    let mut monitor = Monitor::new(sim, &opts, ToothRating::default()).expect("stress stations");
    let (settle, window) = (2.0, 0.2);
    monitor.simulation_mut().advance_to(settle).expect("run");
    let mut worst: Option<StressMaxima> = None;
    let (mut ymin, mut ymax, mut zmin, mut zmax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    let h = 10.0 * monitor.simulation().dt();
    while monitor.simulation().state().time < settle + window {
        let t = monitor.simulation().state().time;
        monitor.simulation_mut().advance_to(t + h).expect("run");
        let o = monitor.outputs();
        (ymin, ymax) = (ymin.min(o.gear1[1]), ymax.max(o.gear1[1]));
        (zmin, zmax) = (zmin.min(o.gear1[2]), zmax.max(o.gear1[2]));
        let m = monitor.shaft_stress().maxima;
        if worst
            .as_ref()
            .is_none_or(|w| m.unified.value > w.unified.value)
        {
            worst = Some(m);
        }
    }
    if let Some(w) = &worst {
        stress_row(out, "10,000 rpm, peak over 2.0–2.2 s", w, yield_strength);
    }
    let _ = writeln!(
        out,
        "\nGear 1 at 10,000 rpm, 2.0–2.2 s: y in [{:.4}, {:.4}] mm (peak-to-peak {:.4} mm), \
         z in [{:.4}, {:.4}] mm (peak-to-peak {:.4} mm).",
        ymin * 1e3,
        ymax * 1e3,
        (ymax - ymin) * 1e3,
        zmin * 1e3,
        zmax * 1e3,
        (zmax - zmin) * 1e3
    );
}

fn table(out: &mut String, title: &str, spec: &RotorSpec, count: usize, with_mesh: bool) {
    let model = RotorModel::new(spec).expect("valid spec");
    let km = with_mesh.then(|| model.mean_mesh_stiffness());
    let speeds = [0.0, 10_000.0];
    let modes: Vec<Vec<SpeedMode>> = speeds
        .iter()
        .map(|rpm| {
            let omega = rpm * std::f64::consts::PI / 30.0;
            rotor_modes_at_speed(&model, omega, km.as_ref().map(|k| k.as_ref()), None)
        })
        .collect::<Result<_, _>>()
        .expect("modal analysis");
    let _ = writeln!(out, "\n### {title} ({} DOF)\n", model.dof_count());
    let _ = writeln!(
        out,
        "| # | 0 rpm [Hz] | kind | 10,000 rpm [Hz] | kind | whirl |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    for (i, (a, b)) in modes[0].iter().zip(&modes[1]).take(count).enumerate() {
        let _ = writeln!(
            out,
            "| {} | {:.2} | {:?} | {:.2} | {:?} | {} |",
            i + 1,
            a.frequency_hz,
            a.kind,
            b.frequency_hz,
            b.kind,
            b.whirl.map_or("-".to_string(), |w| format!("{w:?}"))
        );
    }
}

fn mesh_summary(out: &mut String, spec: &RotorSpec) {
    let model = RotorModel::new(spec).expect("valid spec");
    let Some(mesh) = &model.mesh else { return };
    let g = &mesh.geometry;
    let k = &mesh.stiffness;
    let mm = |v: f64| v * 1e3;
    let _ = writeln!(out, "\n### Gear pair (ISO 21771, ISO 6336-1 method B)\n");
    let _ = writeln!(out, "| quantity | value |\n|---|---|");
    let rows = [
        ("transverse module m_t [mm]", mm(g.transverse_module)),
        (
            "transverse pressure angle α_t [deg]",
            g.transverse_pressure_angle.to_degrees(),
        ),
        (
            "base helix angle β_b [deg]",
            g.base_helix_angle.to_degrees(),
        ),
        ("pitch radii r1, r2 [mm]", mm(g.pitch_radius[0])),
        ("", mm(g.pitch_radius[1])),
        ("base radii r_b1, r_b2 [mm]", mm(g.base_radius[0])),
        ("", mm(g.base_radius[1])),
        ("centre distance a [mm]", mm(g.centre_distance)),
        ("transverse contact ratio ε_α", g.transverse_contact_ratio),
        ("overlap ratio ε_β", g.overlap_ratio),
        ("total contact ratio ε_γ", g.total_contact_ratio),
        (
            "mesh frequency at 10,000 rpm [Hz]",
            g.mesh_frequency_hz(10_000.0),
        ),
        ("c′ [N/(mm·µm)]", k.iso().c_prime),
        ("c_γα [N/(mm·µm)]", k.iso().c_gamma_alpha),
        ("mean mesh stiffness (transverse) [N/m]", k.mean()),
        ("min / max mesh stiffness [N/m]", k.min()),
        ("", k.max()),
        ("mesh damping along the normal [N·s/m]", mesh.damping),
    ];
    for (name, v) in rows {
        let _ = writeln!(out, "| {name} | {v:.6e} |");
    }
}

fn main() {
    let spec = RotorSpec::paper();
    let mut out = String::from("# Paper case: gear mesh and natural frequencies\n");
    mesh_summary(&mut out, &spec);
    table(
        &mut out,
        "Shaft 1 (driver) alone",
        &spec.single_shaft(0),
        12,
        false,
    );
    table(
        &mut out,
        "Shaft 2 (driven) alone",
        &spec.single_shaft(1),
        12,
        false,
    );
    table(&mut out, "Both shafts, no mesh", &spec, 16, false);
    table(
        &mut out,
        "Coupled by the mean mesh stiffness",
        &spec,
        16,
        true,
    );
    dynamic_summary(&mut out, &spec);
    print!("{out}");
    std::fs::create_dir_all("out").expect("create out/");
    std::fs::write("out/summary.md", &out).expect("write summary");
}
