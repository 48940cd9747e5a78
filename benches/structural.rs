//! Structural core timing (not a test): assembly of the paper case and its modal analysis.
//! Budget from the issue: assembly + modal analysis well under 50 ms. The at-rest symmetric
//! eigen-solve is the baseline the other analyses are reported against.
//! Run: `cargo bench --bench structural`.

use std::hint::black_box;
use std::time::Instant;

use helical_gear_rotor::analysis::modal::{campbell, rotor_modes_at_speed, undamped_modes};
use helical_gear_rotor::strength::shaft::{ShaftStress, StressOptions};
use helical_gear_rotor::{RotorModel, RotorSpec};

/// Median wall time [s] of `reps` runs of `f`.
fn median(reps: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2]
}

fn main() {
    let spec = RotorSpec::paper();
    let model = RotorModel::new(&spec).unwrap();
    let omega = 10_000.0 * std::f64::consts::PI / 30.0;
    let assembly = median(51, || {
        black_box(RotorModel::new(black_box(&spec)).unwrap());
    });
    let at_rest = median(31, || {
        black_box(undamped_modes(model.mass.as_ref(), model.stiffness.as_ref()).unwrap());
    });
    let at_speed = median(11, || {
        black_box(rotor_modes_at_speed(&model, omega, None, None).unwrap());
    });
    let speeds: Vec<f64> = (0..=24).map(|i| 500.0 * i as f64).collect();
    let campbell_t = median(3, || {
        black_box(campbell(&model, &speeds, 20, None).unwrap());
    });
    // Stress maxima of a bent and twisted state (what the FMU does every communication step).
    let q: Vec<f64> = (0..model.dof_count())
        .map(|i| 1e-5 * ((i as f64) * 0.37).sin())
        .collect();
    let mut stress = ShaftStress::new(&model, &StressOptions::default()).unwrap();
    let stress_t = median(101, || {
        black_box(stress.maxima(black_box(&q)).unwrap());
    });
    let total = assembly + at_rest + at_speed;
    println!("paper case, {} DOF, one thread", model.dof_count());
    println!("{:<44} {:>10} {:>8}", "step", "ms", "× base");
    for (name, t) in [
        ("assembly (M, K, C, G)", assembly),
        ("undamped modes at rest (baseline)", at_rest),
        ("gyroscopic modes at 10,000 rpm", at_speed),
        ("Campbell, 25 speeds", campbell_t),
        ("stress maxima (continuous), 48 circles", stress_t),
    ] {
        println!("{name:<44} {:>10.4} {:>8.3}", t * 1e3, t / at_rest);
    }
    println!(
        "assembly + modal at rest + at speed: {:.2} ms = {:.2} of the 50 ms budget",
        total * 1e3,
        total / 0.050
    );
}
