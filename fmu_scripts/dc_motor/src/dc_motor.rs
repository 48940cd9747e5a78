//! Separately excited DC motor with a PI speed controller on the armature voltage. Pure
//! physics: knows nothing about FMI (the adapter is `src/fmu.rs`).
//!
//! Armature circuit and rotor (SI units, ω in rad/s):
//! ```text
//! L di/dt = u − R i − k_e ω
//! J dω/dt = k_t i − T_load − b ω
//! ```
//! Two ways to close the mechanical side ([`Shaft`]):
//! - the motor's own inertia: `J` carries the load torque given to it (`J` is then the motor
//!   rotor plus whatever train and load it stands for);
//! - a given speed: ω(t) comes from the driven train, whose mechanical equation is solved
//!   elsewhere with the motor's rotor inertia in it (the rotor FMU's torque-driven mode with
//!   `drive.inertia` = J); the motor then delivers the shaft torque k_t i − b ω.
//!
//! PI speed controller with anti-windup by conditional integration:
//! ```text
//! e = ω_ref − ω,   u_c = K_p e + x_I,   u = clamp(u_c, −U_max, U_max)
//! dx_I/dt = K_i e, except while u_c is saturated and e drives it further out
//! ```
//! with the integrator itself bounded to ±U_max. Integrated by classical RK4 with a
//! substep of at most `dt_max` (default 1e-5 s, ≪ L/R = 20 ms and J R/k² = 10 ms).

use std::f64::consts::PI;

/// rpm → rad/s.
pub const RPM: f64 = PI / 30.0;

/// Motor, controller and solver parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorParams {
    /// Armature resistance R \[Ω\].
    pub r: f64,
    /// Armature inductance L \[H\].
    pub l: f64,
    /// Torque constant k_t \[N·m/A\].
    pub k_t: f64,
    /// Back-EMF constant k_e \[V·s/rad\].
    pub k_e: f64,
    /// Inertia J (motor + reflected train and load) \[kg·m²\].
    pub j: f64,
    /// Viscous friction b \[N·m·s/rad\].
    pub b: f64,
    /// Proportional gain K_p \[V·s/rad\].
    pub kp: f64,
    /// Integral gain K_i \[V/rad\].
    pub ki: f64,
    /// Voltage limit U_max \[V\].
    pub u_max: f64,
    /// Largest RK4 substep \[s\].
    pub dt_max: f64,
}

impl Default for MotorParams {
    /// Sized for the paper's case (132 kW at 10,000 rpm, 126 N·m): at 10,000 rpm the
    /// back-EMF is 524 V and the 252 A of rated torque need 12.6 V more, below U_max =
    /// 600 V. Closed loop (s³ + 50 s² + 10⁴ s + 2·10⁵): a real pole at −21 s⁻¹ and a
    /// pair at 15 Hz, ζ ≈ 0.15; ramp velocity constant K_v = K_i k_t/(R b + k_t k_e) = 40 s⁻¹.
    fn default() -> Self {
        Self {
            r: 0.05,
            l: 1e-3,
            k_t: 0.5,
            k_e: 0.5,
            j: 0.05,
            b: 1e-3,
            kp: 0.5,
            ki: 20.0,
            u_max: 600.0,
            dt_max: 1e-5,
        }
    }
}

impl MotorParams {
    /// Checks signs and finiteness; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("motor.R", self.r),
            ("motor.L", self.l),
            ("motor.k_t", self.k_t),
            ("motor.k_e", self.k_e),
            ("motor.J", self.j),
            ("controller.u_max", self.u_max),
            ("solver.dt", self.dt_max),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} = {v}: must be positive and finite"));
            }
        }
        let non_negative = [
            ("motor.b", self.b),
            ("controller.kp", self.kp),
            ("controller.ki", self.ki),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v}: must be non-negative and finite"));
            }
        }
        Ok(())
    }
}

/// The dynamic state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorState {
    /// Armature current i \[A\].
    pub current: f64,
    /// Speed ω \[rad/s\].
    pub omega: f64,
    /// Controller integrator x_I \[V\].
    pub integral: f64,
}

/// How the armature is driven during a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Drive {
    /// Open loop: a given voltage \[V\] (not limited).
    Voltage(f64),
    /// Closed loop: PI controller on the speed set-point ω_ref \[rad/s\].
    Speed(f64),
}

/// What sets the rotor speed during a step; the closure gives its value at time τ from
/// the start of the step.
#[derive(Clone, Copy, Debug)]
pub enum Shaft<F: Fn(f64) -> f64> {
    /// J dω/dt = k_t i − T_load(τ) − b ω: the load torque \[N·m\] on the motor's inertia.
    Load(F),
    /// ω(τ) \[rad/s\] is given; J does not enter.
    Speed(F),
}

/// The motor with its controller.
#[derive(Clone, Debug, PartialEq)]
pub struct DcMotor {
    pub params: MotorParams,
    pub state: MotorState,
}

impl DcMotor {
    pub fn new(params: MotorParams, state: MotorState) -> Result<Self, String> {
        params.validate()?;
        Ok(Self { params, state })
    }

    /// Controller output before (`.0`) and after (`.1`) the voltage limit.
    fn control(p: &MotorParams, s: &MotorState, drive: Drive) -> (f64, f64) {
        match drive {
            Drive::Voltage(u) => (u, u),
            Drive::Speed(w_ref) => {
                let uc = p.kp * (w_ref - s.omega) + s.integral;
                (uc, uc.clamp(-p.u_max, p.u_max))
            }
        }
    }

    /// Terminal voltage \[V\] in state `s` for `drive`.
    pub fn voltage(&self, drive: Drive) -> f64 {
        Self::control(&self.params, &self.state, drive).1
    }

    /// Electromagnetic torque k_t i \[N·m\].
    pub fn torque(&self) -> f64 {
        self.params.k_t * self.state.current
    }

    /// Time derivatives at state `s`; `load` is None when the speed is given (dω/dt then
    /// comes from the given speed, not from here).
    fn rhs(p: &MotorParams, s: &MotorState, drive: Drive, load: Option<f64>) -> MotorState {
        let (uc, u) = Self::control(p, s, drive);
        let di = (u - p.r * s.current - p.k_e * s.omega) / p.l;
        let dw = load.map_or(0.0, |load| (p.k_t * s.current - load - p.b * s.omega) / p.j);
        let dx = match drive {
            Drive::Voltage(_) => 0.0,
            Drive::Speed(w_ref) => {
                let e = w_ref - s.omega;
                let winding_up = (uc > p.u_max && e > 0.0) || (uc < -p.u_max && e < 0.0);
                if winding_up { 0.0 } else { p.ki * e }
            }
        };
        MotorState {
            current: di,
            omega: dw,
            integral: dx,
        }
    }

    /// Advances by `h` \[s\] with the motor's own inertia under the load torque `load(τ)`
    /// \[N·m\]; `drive(τ)` gives the command at time τ ∈ \[0, h\] from the start of the step.
    pub fn step(&mut self, h: f64, drive: impl Fn(f64) -> Drive, load: impl Fn(f64) -> f64) {
        self.step_with(h, drive, Shaft::Load(load));
    }

    /// Advances by `h` \[s\] (classical RK4, substeps ≤ `dt_max`); with [`Shaft::Speed`] the
    /// state's speed is the given one at every stage and at the end.
    pub fn step_with<F: Fn(f64) -> f64>(
        &mut self,
        h: f64,
        drive: impl Fn(f64) -> Drive,
        shaft: Shaft<F>,
    ) {
        if h <= 0.0 {
            return;
        }
        let n = (h / self.params.dt_max).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let p = self.params;
        // The stage state at τ: a given speed replaces the integrated one.
        let at = |s: MotorState, tau: f64| match &shaft {
            Shaft::Load(_) => s,
            Shaft::Speed(w) => MotorState { omega: w(tau), ..s },
        };
        let load = |tau: f64| match &shaft {
            Shaft::Load(l) => Some(l(tau)),
            Shaft::Speed(_) => None,
        };
        let add = |s: &MotorState, k: &MotorState, f: f64| MotorState {
            current: s.current + f * k.current,
            omega: s.omega + f * k.omega,
            integral: s.integral + f * k.integral,
        };
        for k in 0..n {
            let t = k as f64 * dt;
            let s = at(self.state, t);
            let (t2, t4) = (t + dt / 2.0, t + dt);
            let k1 = Self::rhs(&p, &s, drive(t), load(t));
            let s2 = at(add(&s, &k1, dt / 2.0), t2);
            let k2 = Self::rhs(&p, &s2, drive(t2), load(t2));
            let s3 = at(add(&s, &k2, dt / 2.0), t2);
            let k3 = Self::rhs(&p, &s3, drive(t2), load(t2));
            let s4 = at(add(&s, &k3, dt), t4);
            let k4 = Self::rhs(&p, &s4, drive(t4), load(t4));
            let next = MotorState {
                current: s.current
                    + dt / 6.0 * (k1.current + 2.0 * (k2.current + k3.current) + k4.current),
                omega: s.omega + dt / 6.0 * (k1.omega + 2.0 * (k2.omega + k3.omega) + k4.omega),
                integral: (s.integral
                    + dt / 6.0 * (k1.integral + 2.0 * (k2.integral + k3.integral) + k4.integral))
                    .clamp(-p.u_max, p.u_max),
            };
            self.state = at(next, t4);
        }
    }

    /// The torque delivered to a shaft whose speed is given, k_t i − b ω \[N·m\].
    pub fn shaft_torque(&self) -> f64 {
        self.params.k_t * self.state.current - self.params.b * self.state.omega
    }

    /// Open-loop steady state for voltage `u` and load `t_load`:
    /// ω = (k_t u − R T_load)/(k_t k_e + R b), i = (T_load + b ω)/k_t.
    pub fn open_loop_steady_state(p: &MotorParams, u: f64, t_load: f64) -> MotorState {
        let omega = (p.k_t * u - p.r * t_load) / (p.k_t * p.k_e + p.r * p.b);
        MotorState {
            current: (t_load + p.b * omega) / p.k_t,
            omega,
            integral: 0.0,
        }
    }
}
