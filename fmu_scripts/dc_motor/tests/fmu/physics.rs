//! The motor's physics against closed forms: the open-loop steady state, the step response
//! against the matrix exponential, the armature circuit under a given speed, and the
//! controller.

use dc_motor_pi::dc_motor::*;

fn run(m: &mut DcMotor, t: f64, drive: Drive, load: f64) {
    let h = 1e-3;
    let n = (t / h).round() as usize;
    for _ in 0..n {
        m.step(h, |_| drive, |_| load);
    }
}

/// Exact solution of the linear 2×2 system x' = A x + c (constant voltage and load):
/// x(t) = x_ss + e^{At}(x0 − x_ss), e^{At} by Cayley–Hamilton for complex eigenvalues.
fn exact(p: &MotorParams, u: f64, load: f64, t: f64) -> (f64, f64) {
    let a = [[-p.r / p.l, -p.k_e / p.l], [p.k_t / p.j, -p.b / p.j]];
    let ss = DcMotor::open_loop_steady_state(p, u, load);
    let s = 0.5 * (a[0][0] + a[1][1]);
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let disc = s * s - det;
    assert!(disc < 0.0, "this check expects an underdamped motor");
    let d = (-disc).sqrt();
    let (c, sn) = ((d * t).cos(), (d * t).sin() / d);
    let e = (s * t).exp();
    let m = [
        [e * (c + sn * (a[0][0] - s)), e * sn * a[0][1]],
        [e * sn * a[1][0], e * (c + sn * (a[1][1] - s))],
    ];
    let x0 = [-ss.current, -ss.omega];
    (
        ss.current + m[0][0] * x0[0] + m[0][1] * x0[1],
        ss.omega + m[1][0] * x0[0] + m[1][1] * x0[1],
    )
}

#[test]
fn open_loop_steady_state_matches_the_closed_form() {
    let p = MotorParams::default();
    let (u, load) = (400.0, 126.0);
    let mut m = DcMotor::new(p, MotorState::default()).unwrap();
    run(&mut m, 1.0, Drive::Voltage(u), load);
    let ss = DcMotor::open_loop_steady_state(&p, u, load);
    // ω = (k_t u − R T)/(k_t k_e + R b) = (200 − 6.3)/0.25005 rad/s
    assert!((ss.omega - 193.7 / 0.25005).abs() < 1e-9);
    assert!(
        (m.state.omega - ss.omega).abs() < 1e-6 * ss.omega,
        "{m:?} vs {ss:?}"
    );
    assert!((m.state.current - ss.current).abs() < 1e-6 * ss.current);
}

#[test]
fn step_response_matches_the_matrix_exponential() {
    let p = MotorParams::default();
    let mut m = DcMotor::new(p, MotorState::default()).unwrap();
    let (u, load) = (100.0, 20.0);
    let mut t = 0.0;
    for _ in 0..100 {
        m.step(1e-3, |_| Drive::Voltage(u), |_| load);
        t += 1e-3;
        let (i, w) = exact(&p, u, load, t);
        assert!(
            (m.state.current - i).abs() < 1e-7 * 200.0,
            "t={t}: i {} vs {i}",
            m.state.current
        );
        assert!(
            (m.state.omega - w).abs() < 1e-7 * 200.0,
            "t={t}: ω {} vs {w}",
            m.state.omega
        );
    }
}

#[test]
fn given_speed_leaves_the_armature_circuit_of_the_closed_form() {
    // ω held at ω0 by the driven train, open loop u: L di/dt = u − R i − k_e ω0, so
    // i(t) = (u − k_e ω0)/R (1 − e^{−tR/L}); J does not enter (set absurdly large and
    // small, same answer).
    for j in [1e-9, 1e9] {
        let p = MotorParams {
            j,
            ..MotorParams::default()
        };
        let (u, w0) = (300.0, 500.0);
        let mut m = DcMotor::new(p, MotorState::default()).unwrap();
        let mut t = 0.0;
        for _ in 0..60 {
            m.step_with(1e-3, |_| Drive::Voltage(u), Shaft::Speed(|_| w0));
            t += 1e-3;
            let exact = (u - p.k_e * w0) / p.r * (1.0 - (-t * p.r / p.l).exp());
            assert!(
                (m.state.current - exact).abs() < 1e-9 * exact.abs(),
                "t={t}"
            );
            assert_eq!(m.state.omega, w0);
        }
        assert_eq!(m.shaft_torque(), p.k_t * m.state.current - p.b * w0);
    }
}

#[test]
fn electrical_time_constant_with_the_rotor_locked() {
    // J → ∞ locks the rotor: i(t) = u/R (1 − e^{−t R/L}).
    let p = MotorParams {
        j: 1e15,
        ..MotorParams::default()
    };
    let tau = p.l / p.r;
    let u = 10.0;
    let mut m = DcMotor::new(p, MotorState::default()).unwrap();
    m.step(tau, |_| Drive::Voltage(u), |_| 0.0);
    let want = u / p.r * (1.0 - (-1.0f64).exp());
    assert!(
        (m.state.current - want).abs() < 1e-9 * want,
        "{} vs {want}",
        m.state.current
    );
    assert!(m.state.omega.abs() < 1e-9);
}

#[test]
fn mechanical_time_constant_with_a_small_inductance() {
    // L → 0: first order ω' = (k_t u/R − (k_t k_e/R + b) ω)/J, τ_m = J/(k_t k_e/R + b).
    let p = MotorParams {
        l: 1e-6,
        dt_max: 1e-6,
        ..MotorParams::default()
    };
    let g = p.k_t * p.k_e / p.r + p.b;
    let tau = p.j / g;
    let u = 100.0;
    let w_ss = p.k_t * u / p.r / g;
    let mut m = DcMotor::new(p, MotorState::default()).unwrap();
    m.step(tau, |_| Drive::Voltage(u), |_| 0.0);
    let want = w_ss * (1.0 - (-1.0f64).exp());
    // the electrical lag L/R = 20 µs shifts the response by ≈ L/R/τ_m = 0.2 %
    assert!(
        (m.state.omega - want).abs() < 5e-3 * want,
        "{} vs {want}",
        m.state.omega
    );
}

#[test]
fn pi_controller_tracks_a_ramp_and_rejects_a_load_step() {
    let p = MotorParams::default();
    let mut m = DcMotor::new(p, MotorState::default()).unwrap();
    let target = 10_000.0 * RPM;
    let ramp = 1.5;
    let h = 1e-3;
    let mut t: f64 = 0.0;
    let load = |t: f64, w: f64| 126.0 * (w / target).powi(2) + if t >= 2.0 { 25.0 } else { 0.0 };
    let mut max_u: f64 = 0.0;
    while t < 2.5 - 1e-9 {
        let w_ref = target * (t.min(ramp) / ramp);
        let l = load(t, m.state.omega);
        m.step(h, |_| Drive::Speed(w_ref), |_| l);
        max_u = max_u.max(m.voltage(Drive::Speed(w_ref)));
        t += h;
    }
    let err = (m.state.omega - target).abs() / target;
    assert!(err < 1e-3, "speed error {err}");
    assert!(max_u <= p.u_max);
    // steady state: k_t i = T_load + b ω
    let want_i = (126.0 + 25.0 + p.b * target) / p.k_t;
    assert!(
        (m.state.current - want_i).abs() < 0.01 * want_i,
        "{} vs {want_i}",
        m.state.current
    );
}

#[test]
fn anti_windup_limits_the_overshoot_of_a_saturated_step() {
    // K_p e = 1047 V at the step: the voltage saturates at 600 V for a while.
    let p = MotorParams {
        kp: 2.0,
        ..MotorParams::default()
    };
    let mut m = DcMotor::new(p, MotorState::default()).unwrap();
    let target = 5_000.0 * RPM;
    let mut peak: f64 = 0.0;
    let mut saturated = false;
    for _ in 0..2000 {
        m.step(1e-3, |_| Drive::Speed(target), |_| 0.0);
        peak = peak.max(m.state.omega);
        saturated |= m.voltage(Drive::Speed(target)).abs() >= p.u_max;
    }
    assert!(saturated, "the step should saturate the voltage");
    assert!(m.state.integral.abs() <= p.u_max);
    assert!(peak < 1.25 * target, "overshoot {}", peak / target - 1.0);
    assert!((m.state.omega - target).abs() < 1e-3 * target);
}
