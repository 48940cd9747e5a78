//! Bit-for-bit regression of the FMU's outputs: fixed runs through the C ABI (the packaged
//! library as a master drives it) hashed with FNV-1a 64 over the bits of every output after
//! every step and of every calculated parameter, compared with the hashes recorded when the
//! run was last accepted. A refactoring must leave them unchanged; a deliberate change of
//! the physics or the solver's arithmetic updates the recorded value in the same commit,
//! saying why.
//!
//! The bits depend on the machine's SIMD level: the reduced path's dense kernel and faer's
//! dense factorizations use AVX2 + FMA where the CPU has them (run-time dispatch). The
//! hashes were recorded on x86-64 with AVX2 and FMA and without AVX-512; elsewhere the test
//! says so and checks only that the run completes.

use crate::support::*;

/// Hashes recorded on x86-64 with AVX2 + FMA, without AVX-512: (every output but the
/// stress outputs, the stress outputs).
///
/// The first of each pair was recorded before the stress outputs were split off (the
/// outputs then hashed, less `stress.*`) and is unchanged since. The stress hashes were
/// recorded when the maxima became the continuous ones around the circumference
/// (docs/model.md#stress-recovery; tests/physics/circumference.rs checks them against a dense
/// reference).
const PAPER_CASE_RIPPLE: (u64, u64) = (0xbc73_383c_24ef_bd3a, 0xa840_4c13_22c0_395f);
const REDUCED_RIPPLE: (u64, u64) = (0xda27_1013_d7c0_fdde, 0x451a_acff_cb7c_db90);
/// The first re-recorded when the frame's inertial load −Ω̇ M_s u entered the force vector
/// (docs/model.md#drive-modes): a speed ramp now loads the whole train.
const SPEED_RAMP: (u64, u64) = (0xda2a_b5be_b9a0_f6ca, 0xba0b_97a1_3dd5_e172);

/// FNV-1a 64 over little-endian f64 bits.
fn hash(values: impl IntoIterator<Item = f64>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in values {
        for b in v.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

fn recorded_machine() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
            && !std::arch::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The calculated parameters the hashes cover: all but the damping ratios `modal.zeta*`,
/// added after the hashes were recorded (their checks live in tests/physics/damped_modes.rs).
fn calculated() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::CalculatedParameter)
        .filter(|v| !v.name.starts_with("modal.zeta"))
        .map(|v| v.vr)
        .collect()
}

/// Outputs added after the hashes were first recorded: hashing them would change every
/// hash while the physics of the recorded ones stays bit-identical. Their own checks live
/// in tests/physics/drive_modes.rs, tests/fmu/fmi2_abi.rs, tests/physics/shaft_stress.rs and
/// tests/physics/tooth_strength.rs.
const ADDED_OUTPUTS: [&str; 13] = [
    "drive.speed",
    "load.speed",
    "drive.torque",
    "stress.fatigue_safety",
    "gear.contact_stress",
    "gear.contact_safety",
    "mesh.force_peak",
    "gear.dynamic_factor",
    "gear1.root_stress",
    "gear2.root_stress",
    "gear1.bending_safety",
    "gear2.bending_safety",
    "mesh.contact",
];

/// The outputs the recorded hashes cover: (all but the stress outputs, the stress outputs).
fn recorded_outputs() -> (Vec<u32>, Vec<u32>) {
    let outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output && !ADDED_OUTPUTS.contains(&v.name));
    let (stress, other): (Vec<&VariableInfo>, Vec<&VariableInfo>) =
        outputs.partition(|v| v.name.starts_with("stress."));
    (
        other.iter().map(|v| v.vr).collect(),
        stress.iter().map(|v| v.vr).collect(),
    )
}

/// `steps` communication steps of `h` from an initialized instance: the torque follows the
/// paper's 32 Hz ripple (126 ± 12.6 N·m, held over each step), the speed ramps at
/// `speed_rate` [rpm/s] through the input derivative. Hash of the calculated parameters and
/// output after every step, the stress outputs apart.
fn run_hash(f: &Fmu, steps: usize, h: f64, speed_rate: f64) -> (u64, u64) {
    let (outs, stress_outs) = recorded_outputs();
    let mut values = f.get(&calculated()).unwrap();
    let mut stress = Vec::new();
    for i in 0..steps {
        let t = h * i as f64;
        let torque = 126.0 + 12.6 * (2.0 * std::f64::consts::PI * 32.0 * t).sin();
        assert_eq!(f.set(VR_INPUT_TORQUE, torque), fmi2OK);
        if speed_rate != 0.0 {
            assert_eq!(f.set(VR_INPUT_SPEED, 10_000.0 + speed_rate * t), fmi2OK);
            let (vr, order) = (VR_INPUT_SPEED, 1);
            let status =
                unsafe { (api().fmi2SetRealInputDerivatives)(f.c, &vr, 1, &order, &speed_rate) };
            assert_eq!(status, fmi2OK);
        }
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.sink.dump());
        values.extend(f.get(&outs).unwrap());
        stress.extend(f.get(&stress_outs).unwrap());
    }
    (hash(values), hash(stress))
}

fn check(name: &str, got: (u64, u64), recorded: (u64, u64)) {
    if recorded_machine() {
        assert_eq!(
            got, recorded,
            "{name}: the outputs changed bit for bit against the recorded run \
             (got {:#018x}, {:#018x}); a deliberate change updates the constant in tests/fmu/regression.rs",
            got.0, got.1
        );
    } else {
        eprintln!(
            "{name}: hashes {:#018x}, {:#018x}; recorded on x86-64 AVX2 + FMA only, not compared",
            got.0, got.1
        );
    }
}

#[test]
fn paper_case_with_torque_ripple_is_bit_identical() {
    let f = new_fmu();
    f.init();
    check(
        "paper case",
        run_hash(&f, 500, 1e-4, 0.0),
        PAPER_CASE_RIPPLE,
    );
}

#[test]
fn reduced_model_with_torque_ripple_is_bit_identical() {
    let f = new_fmu();
    assert_eq!(f.set_int(VR_SOLVER_REDUCTION, 40), fmi2OK);
    f.init();
    check(
        "reduced, m = 40",
        run_hash(&f, 300, 1e-4, 0.0),
        REDUCED_RIPPLE,
    );
}

#[test]
fn speed_ramp_is_bit_identical() {
    let f = new_fmu();
    f.init();
    check("speed ramp", run_hash(&f, 200, 1e-4, -20_000.0), SPEED_RAMP);
}
