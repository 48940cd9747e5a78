//! Robustness of the rotor through its C ABI: bad values of every parameter (the list read
//! from modelDescription.xml, the rule for each from the physics), bad `model.config`
//! files, refused huge steps, long runs and the divergence path. Threads, loading and
//! unloading the library and the leak cycles that `valgrind` checks
//! (docs/fmu.md#guarantees) are the test kit's generic checks (`tests/fmu/conformance.rs`:
//! `conformance_fmi2::threads_are_bit_identical_to_sequential_runs`,
//! `loading_and_unloading_the_library_repeatedly`, `leak_cycles`).

#![allow(non_upper_case_globals, clippy::type_complexity)]

use crate::support::*;

const H: f64 = 1e-4;

// ---- the variable table, read from the XML (not from the generated Rust table) ---------

#[derive(Debug, Clone)]
struct XmlVar {
    name: String,
    vr: u32,
    causality: String,
    ty: String,
    min: Option<f64>,
    max: Option<f64>,
    start: Option<String>,
}

fn xml_variables() -> Vec<XmlVar> {
    use quick_xml::events::Event;
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let mut r = quick_xml::Reader::from_str(&text);
    let mut vars = Vec::new();
    let mut cur: Option<XmlVar> = None;
    let attr = |e: &quick_xml::events::BytesStart, k: &str| -> Option<String> {
        e.attributes()
            .flatten()
            .find(|a| a.key.as_ref() == k)
            .map(|a| {
                a.normalized_value(quick_xml::XmlVersion::Explicit1_0)
                    .unwrap()
                    .into_owned()
            })
    };
    loop {
        match r.read_event().unwrap() {
            Event::Start(e) if e.name().as_ref() == "ScalarVariable" => {
                cur = Some(XmlVar {
                    name: attr(&e, "name").unwrap(),
                    vr: attr(&e, "valueReference").unwrap().parse().unwrap(),
                    causality: attr(&e, "causality").unwrap_or_else(|| "local".into()),
                    ty: String::new(),
                    min: None,
                    max: None,
                    start: None,
                });
            }
            Event::Empty(e) | Event::Start(e) if cur.is_some() => {
                let v = cur.as_mut().unwrap();
                v.ty = e.name().as_ref().to_owned();
                v.min = attr(&e, "min").map(|s| s.parse().unwrap());
                v.max = attr(&e, "max").map(|s| s.parse().unwrap());
                v.start = attr(&e, "start");
            }
            Event::End(e) if e.name().as_ref() == "ScalarVariable" => {
                vars.push(cur.take().unwrap());
            }
            Event::Eof => break,
            _ => {}
        }
    }
    vars
}

/// The physical rule of each parameter: which values a rotor can be built from.
#[derive(Debug, Clone, Copy)]
enum Rule {
    /// > 0 (a length, a modulus, a density, a mass, a stiffness that carries load).
    Positive,
    /// ≥ 0 (a damping, an inertia, an unbalance, a bearing's direct stiffness).
    NonNegative,
    /// any finite value (cross-coupled stiffness may have either sign).
    Finite,
    /// an open/closed interval.
    Interval(f64, bool, f64, bool),
    /// at least a bound (Newmark β ≥ (γ + 1/2)²/4 = 1/4 at the default γ = 1/2).
    AtLeast(f64),
    /// `solver.dt`: 0 (automatic) or ≥ 1e-8 s.
    ZeroOrAtLeast(f64),
}

fn rule(name: &str) -> Rule {
    use Rule::*;
    match name {
        "shaft.length"
        | "shaft.radius"
        | "material.E"
        | "material.rho"
        | "material.yield_strength"
        | "bearing.kx_stop"
        | "gear1.mass"
        | "gear2.mass"
        | "gear.normal_module"
        | "gear.face_width"
        | "load.torsional_stiffness"
        | "drive.torsional_stiffness" => Positive,
        "bearing.kyy"
        | "bearing.kzz"
        | "bearing.cyy"
        | "bearing.czz"
        | "gear1.Id"
        | "gear1.Ip"
        | "gear2.Id"
        | "gear2.Ip"
        | "gear.mesh_damping_ratio"
        | "mesh.backlash"
        | "unbalance1.mass"
        | "unbalance1.eccentricity"
        | "unbalance2.mass"
        | "unbalance2.eccentricity"
        | "load.torsional_damping"
        | "drive.torsional_damping"
        | "load.inertia"
        | "drive.inertia"
        | "damping.ratio"
        | "damping.f_i"
        | "damping.f_j" => NonNegative,
        "bearing.kyz" | "bearing.kzy" => Finite,
        "material.nu" => Interval(-1.0, false, 0.5, false),
        // 0 < endurance limit ≤ tensile strength (the other at its default, 1080 and 540 MPa).
        "material.endurance_limit" => Interval(0.0, false, 1080e6, true),
        "material.tensile_strength" => AtLeast(540e6),
        "gear.contact_limit" | "gear.bending_limit" => Positive,
        // ISO 6336-1 load factors, of order 1; at most 1000 so that the root stress, linear
        // in their product, stays finite.
        "gear.application_factor" | "gear.face_load_factor" | "gear.transverse_load_factor" => {
            Interval(1.0, true, 1e3, true)
        }
        "gear.helix_angle" => Interval(0.0, true, 45.0, false),
        "gear.normal_pressure_angle" => Interval(0.0, false, 35.0, false),
        "ust.b" => Interval(0.0, true, 1.0, true),
        "ust.alpha" => Interval(0.0, false, 1.0, true),
        // γ ≥ 1/2 and β ≥ (γ + 1/2)²/4: with the default β = 1/4 only γ = 1/2 is stable
        "newmark.gamma" => Interval(0.5, true, 0.5, true),
        "newmark.beta" => AtLeast(0.25),
        "solver.dt" => ZeroOrAtLeast(1e-8),
        other => {
            panic!("no physical rule for parameter {other}: add one to tests/fmu/robustness.rs")
        }
    }
}

/// Must the physics refuse `x`? `None`: either answer is acceptable (e.g. 1e300 for a
/// length: a valid number, an absurd rotor), as long as a refusal names the parameter.
fn must_refuse(r: Rule, x: f64) -> Option<bool> {
    use Rule::*;
    if !x.is_finite() {
        return Some(true);
    }
    let refuse = match r {
        Positive => x <= 0.0,
        NonNegative => x < 0.0,
        Finite => false,
        Interval(lo, lo_in, hi, hi_in) => {
            (if lo_in { x < lo } else { x <= lo }) || (if hi_in { x > hi } else { x >= hi })
        }
        AtLeast(lo) => x < lo,
        ZeroOrAtLeast(lo) => x != 0.0 && x < lo,
    };
    if refuse {
        Some(true)
    } else if x.abs() >= 1e100 || (x != 0.0 && x.abs() < 1e-100) {
        None
    } else {
        Some(false)
    }
}

/// Initializes a fresh instance with one Real parameter at `x`. Returns the status of the
/// set, of ExitInitializationMode and the log.
fn try_real(v: &XmlVar, x: f64) -> (fmi2Status, Option<fmi2Status>, Fmu) {
    let a = api();
    let f = new_fmu();
    unsafe {
        assert_eq!((a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
    }
    let set = f.set(v.vr, x);
    if set != fmi2OK {
        return (set, None, f);
    }
    let exit = unsafe { (a.fmi2ExitInitializationMode)(f.c) };
    (set, Some(exit), f)
}

/// After a successful initialization: the calculated parameters and the outputs after a
/// step are finite, or the step is discarded with its reason.
fn check_usable(f: &Fmu, what: &str) {
    let calculated: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::CalculatedParameter)
        .map(|v| v.vr)
        .collect();
    let c = f.get(&calculated).unwrap();
    assert!(
        c.iter().all(|x| x.is_finite()),
        "{what}: calculated parameters {c:?}"
    );
    // fmi2Warning: a solver.dt that aliases the mesh says so.
    let s = f.step(0.0, H);
    assert!(
        s == fmi2OK || s == fmi2Warning || s == fmi2Discard,
        "{what}: step {s:?} {}",
        f.sink.dump()
    );
    if s == fmi2Discard {
        assert!(
            f.sink.contains("failed at t ="),
            "{what}: {}",
            f.sink.dump()
        );
    }
    let o = f
        .get(&outputs())
        .unwrap_or_else(|s| panic!("{what}: outputs {s:?}: {}", f.sink.dump()));
    assert!(o.iter().all(|x| x.is_finite()), "{what}: outputs {o:?}");
}

#[test]
fn every_real_parameter_refuses_invalid_values_naming_itself() {
    let vars = xml_variables();
    let reals: Vec<&XmlVar> = vars
        .iter()
        .filter(|v| v.causality == "parameter" && v.ty == "Real")
        .collect();
    assert!(
        reals.len() >= 30,
        "{} Real parameters in the XML",
        reals.len()
    );
    let mut cases = 0;
    for v in reals {
        let r = rule(&v.name);
        let start: f64 = v.start.as_deref().unwrap().parse().unwrap();
        let values = [
            0.0,
            -1.0,
            -start.abs().max(1.0) * 2.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            5e-324,
            start * 1e6,
        ];
        for x in values {
            cases += 1;
            let what = format!("{} = {x}", v.name);
            let (set, exit, f) = try_real(v, x);
            let declared_out = v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m);
            if !x.is_finite() || declared_out {
                // refused by the layer at fmi2SetReal, naming the variable
                assert_eq!(set, fmi2Error, "{what}");
                assert!(f.sink.contains(&v.name), "{what}: {}", f.sink.dump());
                continue;
            }
            assert_eq!(set, fmi2OK, "{what}: {}", f.sink.dump());
            let exit = exit.unwrap();
            assert!(initialized(exit) || exit == fmi2Error, "{what}: {exit:?}");
            match must_refuse(r, x) {
                Some(true) => assert_eq!(exit, fmi2Error, "{what} accepted"),
                // plausible values of the physics must be accepted, except where the rotor
                // as a whole cannot be built (e.g. gears that cannot mesh)
                Some(false) if x.abs() < 1e10 && exit == fmi2Error => assert!(
                    f.sink.contains("gear") || f.sink.contains("damping"),
                    "{what} refused: {}",
                    f.sink.dump()
                ),
                _ => {}
            }
            if exit == fmi2Error {
                assert!(
                    f.sink.contains(&v.name),
                    "{what}: the message does not name the parameter: {}",
                    f.sink.dump()
                );
                assert!(!f.sink.contains("panic"), "{what}: {}", f.sink.dump());
                // fixing the parameter makes the same instance usable
                let fix: f64 = start;
                assert_eq!(f.set(v.vr, fix), fmi2OK);
                assert_eq!(
                    unsafe { (api().fmi2ExitInitializationMode)(f.c) },
                    PAPER_INIT,
                    "{what}: fixed"
                );
                check_usable(&f, &what);
            } else {
                check_usable(&f, &what);
            }
        }
    }
    eprintln!("{cases} Real parameter cases");
}

#[test]
fn every_integer_parameter_refuses_invalid_codes_naming_itself() {
    let vars = xml_variables();
    let ints: Vec<&XmlVar> = vars
        .iter()
        .filter(|v| v.causality == "parameter" && v.ty == "Integer")
        .collect();
    assert!(ints.len() >= 5);
    let a = api();
    for v in ints {
        // (value, must be refused?) from the physics of each switch
        let cases: Vec<(i32, Option<bool>)> = match v.name.as_str() {
            "shaft.elements" => vec![
                (0, Some(true)),
                (-2, Some(true)),
                (1, Some(true)),
                (3, Some(true)),
                (2, Some(false)),
                (66, Some(false)), // above 780 DOF: natural frequencies from a Ritz basis
                (130, Some(true)), // above the cap of 128 (dense static solve, O(n³))
                (1_000_000, Some(true)),
                (i32::MAX, Some(true)),
                (i32::MIN, Some(true)),
            ],
            "gear1.teeth" | "gear2.teeth" => vec![
                (0, Some(true)),
                (-1, Some(true)),
                (i32::MIN, Some(true)),
                (1, Some(true)), // undercut: cannot mesh
                (1_000_000, None),
                (i32::MAX, None),
            ],
            "mesh.model" => vec![
                (-1, Some(true)),
                (0, Some(false)),
                (2, Some(true)), // table without a model.config
                (3, Some(true)),
                (i32::MAX, Some(true)),
            ],
            "unbalance.model" => vec![
                (-1, Some(true)),
                (0, Some(false)),
                (1, Some(false)),
                (3, Some(true)),
                (i32::MIN, Some(true)),
            ],
            "unbalance.paper_faithful" => vec![
                (-1, Some(true)),
                (1, Some(false)),
                (2, Some(true)),
                (i32::MAX, Some(true)),
            ],
            "solver.reduction" => vec![
                (-1, Some(true)),
                (0, Some(false)),
                (1, Some(false)),
                (40, Some(false)),
                (1000, Some(false)), // more modes than DOF: the basis spans everything
                (1001, Some(true)),
                (i32::MAX, Some(true)),
                (i32::MIN, Some(true)),
            ],
            "drive.mode" => vec![
                (-1, Some(true)),
                (1, Some(false)),
                (2, Some(false)),
                (3, Some(true)),
                (i32::MAX, Some(true)),
                (i32::MIN, Some(true)),
            ],
            other => panic!("no physical rule for Integer parameter {other}"),
        };
        for (x, refuse) in cases {
            let what = format!("{} = {x}", v.name);
            let f = new_fmu();
            unsafe {
                assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
            }
            assert_eq!(f.set_int(v.vr, x), fmi2OK, "{what}");
            let exit = unsafe { (a.fmi2ExitInitializationMode)(f.c) };
            assert!(initialized(exit) || exit == fmi2Error, "{what}");
            if let Some(r) = refuse {
                assert_eq!(exit == fmi2Error, r, "{what}: {}", f.sink.dump());
            }
            if exit == fmi2Error {
                assert!(f.sink.contains(&v.name), "{what}: {}", f.sink.dump());
                assert!(!f.sink.contains("panic"), "{what}: {}", f.sink.dump());
            } else {
                check_usable(&f, &what);
            }
        }
    }
}

#[test]
fn bad_model_config_files_fail_initialization_naming_model_config() {
    let dir = std::env::temp_dir().join(format!("hgr_robust_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_owned()
    };
    let cases = [
        dir.join("missing.json").to_str().unwrap().to_owned(),
        dir.to_str().unwrap().to_owned(), // a directory
        "/dev/zero".to_owned(),           // endless: must not be read
        "/dev/null".to_owned(),
        file("empty.json", ""),
        file("array.json", "[]"),
        file("truncated.json", "{\"shafts\": [{\"material\": "),
        file("nan.json", "{\"shafts\": NaN}"),
        file("wrong.json", "{\"shafts\": 3}"),
        file("binary.json", "\u{0}\u{1}\u{2}\u{ff}"),
        "relative/needs/resources.json".to_owned(),
    ];
    let a = api();
    for c in &cases {
        let f = new_fmu();
        unsafe { assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK) };
        assert_eq!(f.set_str(VR_MODEL_CONFIG, c), fmi2OK);
        let exit = unsafe { (a.fmi2ExitInitializationMode)(f.c) };
        assert_eq!(exit, fmi2Error, "{c}");
        assert!(f.sink.contains("model.config"), "{c}: {}", f.sink.dump());
        assert_eq!(f.set_str(VR_MODEL_CONFIG, ""), fmi2OK);
        assert_eq!(unsafe { (a.fmi2ExitInitializationMode)(f.c) }, PAPER_INIT);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn huge_steps_and_tiny_solver_steps_are_refused_not_hung() {
    let f = new_fmu();
    f.init();
    for h in [1e300, 1e6, f64::MAX] {
        assert_eq!(f.step(0.0, h), fmi2Error, "h = {h}");
        assert!(f.sink.contains("internal steps"), "{}", f.sink.dump());
    }
    assert_eq!(f.step(0.0, H), fmi2OK, "unchanged by the refusals");
    // a 10 s step is long but allowed (566,667 internal steps)
    let (_, exit, g) = try_real(
        &XmlVar {
            name: "solver.dt".into(),
            vr: VR_SOLVER_DT,
            causality: "parameter".into(),
            ty: "Real".into(),
            min: Some(0.0),
            max: None,
            start: None,
        },
        1e-12,
    );
    assert_eq!(exit, Some(fmi2Error));
    assert!(
        g.sink.contains("solver.dt = 0.000000000001"),
        "{}",
        g.sink.dump()
    );
}

// ---- long runs and divergence -------------------------------------------------------------

/// Runs `seconds` of the paper case at communication steps `h` and returns, per second,
/// the largest |gear1.y|, |gear1.theta_x − its mean| and |mesh.force|.
fn long_run(f: &Fmu, seconds: f64, h: f64) -> Vec<[f64; 3]> {
    let n = (seconds / h).round() as usize;
    let per_second = (1.0 / h).round() as usize;
    let vrs = [VR_GEAR1_Y, VR_GEAR1_THETA_X, VR_MESH_FORCE];
    let mut out = Vec::new();
    let mut window = [0.0f64; 3];
    let mut theta = Vec::with_capacity(per_second);
    for k in 0..n {
        let t = k as f64 * h;
        let s = f.step(t, h);
        assert_eq!(s, fmi2OK, "t = {t}: {}", f.sink.dump());
        let v = f.get(&vrs).unwrap();
        assert!(v.iter().all(|x| x.is_finite()), "t = {t}: {v:?}");
        window[0] = window[0].max(v[0].abs());
        theta.push(v[1]);
        window[2] = window[2].max(v[2].abs());
        if (k + 1) % per_second == 0 {
            let mean = theta.iter().sum::<f64>() / theta.len() as f64;
            window[1] = theta.iter().map(|x| (x - mean).abs()).fold(0.0, f64::max);
            out.push(window);
            window = [0.0; 3];
            theta.clear();
        }
    }
    out
}

fn long_seconds() -> f64 {
    std::env::var("HGR_LONG_RUN_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20.0)
}

/// 20 s of the paper case stay bounded: no second's amplitude exceeds the first's by 10 %.
/// With `unbalance.paper_faithful` = 1 the paper's K_u(θx, θx) = +m e² Θ̇² is a positive
/// torsional stiffness on each gear here (0.2 × 0.02² × 1047² ≈ 88 N·m/rad on gear 1,
/// ≈ 7 N·m/rad on gear 2 turning at Ω·z1/z2, beside the load coupling's 1e5 N·m/rad): the paper's growing torsional mode does not appear, and the
/// run stays bounded too (measured; the test asserts it).
#[test]
fn twenty_seconds_of_the_paper_case_stay_bounded_with_and_without_the_paper_term() {
    let seconds = long_seconds();
    for faithful in [0, 1] {
        let f = new_fmu();
        assert_eq!(f.set_int(VR_UNBALANCE_PAPER_FAITHFUL, faithful), fmi2OK);
        f.init();
        let started = std::time::Instant::now();
        let w = long_run(&f, seconds, 1e-3);
        eprintln!(
            "paper_faithful = {faithful}: {seconds} s simulated in {:.1} s; per-second maxima \
             |gear1.y|, |gear1.theta_x - mean|, |mesh.force|: first {:?}, last {:?}",
            started.elapsed().as_secs_f64(),
            w.first().unwrap(),
            w.last().unwrap()
        );
        let first = w[0];
        for (s, win) in w.iter().enumerate().skip(1) {
            for c in 0..3 {
                assert!(
                    win[c] <= 1.1 * first[c] + 1e-12,
                    "paper_faithful = {faithful}: second {s}, quantity {c}: {} > 1.1 × {}",
                    win[c],
                    first[c]
                );
            }
        }
    }
}

/// A physically unstable rotor (a large cross-coupled bearing stiffness, which feeds
/// forward whirl) grows until the divergence check stops it: fmi2Discard with the cause
/// and time in the log, the state rolled back to the step's start, outputs finite.
#[test]
fn a_growing_mode_is_detected_and_reported_never_nan() {
    let f = new_fmu();
    assert_eq!(f.set(VR_BEARING_KYZ, 5e9), fmi2OK);
    assert_eq!(f.set(VR_BEARING_KZY, -5e9), fmi2OK);
    f.init();
    let h = 1e-3;
    let mut t = 0.0;
    let mut last = f.get(&outputs()).unwrap();
    let mut discarded = false;
    for _ in 0..5000 {
        match f.step(t, h) {
            fmi2OK => {
                t += h;
                last = f.get(&outputs()).unwrap();
                assert!(last.iter().all(|x| x.is_finite()), "t = {t}");
            }
            fmi2Discard => {
                discarded = true;
                break;
            }
            s => panic!("{s:?} at t = {t}: {}", f.sink.dump()),
        }
    }
    assert!(discarded, "no divergence detected in {t} s");
    eprintln!("cross-coupled bearings: discarded at t = {t}");
    assert!(f.sink.contains("diverged at t ="), "{}", f.sink.dump());
    assert!(
        f.sink.contains(&format!("step from t = {t:e}")),
        "{}",
        f.sink.dump()
    );
    let after = f.get(&outputs()).unwrap();
    assert_eq!(after, last, "rolled back to the step's start");
    let mut lst = 0.0;
    unsafe {
        assert_eq!(
            (api().fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, &mut lst),
            fmi2OK
        );
    }
    assert_eq!(lst, t);
    assert_eq!(f.step(t, h), fmi2Error, "no step in StepFailed");
}
