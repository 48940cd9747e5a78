//! The thin FMI adapter of the DC motor: parameters → [`DcMotor`], inputs → [`Drive`] and
//! load, outputs and state bytes. Everything FMI (state machine, values, snapshots,
//! rollback, C ABI) is the generic runtime `fmi-export`.

use crate::dc_motor::{DcMotor, Drive, MotorParams, MotorState, RPM, Shaft};
use crate::variables::*;
use fmi_export::bytes::{Reader, Writer};
use fmi_export::{BuildEnv, FmuModel, Inputs, ParameterValues, StepFailure};

/// The motor FMU's model.
pub struct DcMotorFmu {
    motor: DcMotor,
    /// Speed set-point \[rad/s\] at the current communication point (end of the last step):
    /// the `voltage` output is the controller's output for it, so outputs do not depend
    /// on the inputs directly.
    setpoint: f64,
    /// `motor.speed_input`: the speed is the input `shaft_speed`.
    speed_input: bool,
}

/// The most RK4 substeps one fmi2DoStep/fmi3DoStep takes: a longer step (a huge
/// communication step, or a tiny `solver.dt`) is refused before anything changes instead
/// of running for hours (1e7 substeps of the default 1e-5 s are 100 s).
pub const MAX_SUBSTEPS_PER_DOSTEP: f64 = 1e7;

// The motor's 34 `fmi2*` and 75 `fmi3*` C symbols (DcMotorPI.fmu and DcMotorPI-fmi3.fmu).
fmi_export::export_fmi2!(DcMotorFmu);
fmi_export::export_fmi3!(DcMotorFmu);

fn finite(p: &ParameterValues, vr: u32, name: &str) -> Result<f64, String> {
    let v = p.real(vr);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{name} = {v}: must be finite"))
    }
}

impl FmuModel for DcMotorFmu {
    const INFO: &'static ModelInfo = &MODEL_INFO;

    fn build(p: &ParameterValues, _env: &BuildEnv<'_>) -> Result<Self, String> {
        let params = MotorParams {
            r: p.real(VR_MOTOR_R),
            l: p.real(VR_MOTOR_L),
            k_t: p.real(VR_MOTOR_K_T),
            k_e: p.real(VR_MOTOR_K_E),
            j: p.real(VR_MOTOR_J),
            b: p.real(VR_MOTOR_B),
            kp: p.real(VR_CONTROLLER_KP),
            ki: p.real(VR_CONTROLLER_KI),
            u_max: p.real(VR_CONTROLLER_U_MAX),
            dt_max: p.real(VR_SOLVER_DT),
        };
        let speed_input = match p.integer(VR_MOTOR_SPEED_INPUT) {
            0 => false,
            1 => true,
            other => {
                return Err(format!(
                    "motor.speed_input = {other}: must be 0 (own inertia) or 1 (speed input)"
                ));
            }
        };
        finite(p, VR_SHAFT_SPEED, "shaft_speed")?;
        let omega = finite(p, VR_SPEED_START, "speed_start")? * RPM;
        let setpoint = finite(p, VR_SPEED_SETPOINT, "speed_setpoint")? * RPM;
        let load = finite(p, VR_LOAD_TORQUE, "load_torque")?;
        // Start in equilibrium at speed_start: the current carries the friction and load,
        // the integrator holds the voltage that drives it.
        let current = (load + params.b * omega) / params.k_t;
        let hold = params.r * current + params.k_e * omega;
        let state = MotorState {
            current,
            omega,
            integral: hold.clamp(-params.u_max, params.u_max),
        };
        Ok(Self {
            motor: DcMotor::new(params, state)?,
            setpoint,
            speed_input,
        })
    }

    fn check_step(&self, _t: f64, h: f64) -> Result<(), String> {
        let dt = self.motor.params.dt_max;
        let substeps = (h / dt).ceil();
        if substeps > MAX_SUBSTEPS_PER_DOSTEP {
            return Err(format!(
                "it needs {substeps:e} RK4 substeps of at most solver.dt = {dt:e} s, more than \
                 the limit {MAX_SUBSTEPS_PER_DOSTEP:e} per DoStep; use shorter communication steps"
            ));
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, inputs: &Inputs<'_>) -> Result<(), StepFailure> {
        let sp = |tau: f64| inputs.at(VR_SPEED_SETPOINT, t + tau) * RPM;
        let drive = |tau| Drive::Speed(sp(tau));
        if self.speed_input {
            let speed = |tau: f64| inputs.at(VR_SHAFT_SPEED, t + tau) * RPM;
            self.motor.step_with(h, drive, Shaft::Speed(speed));
        } else {
            let load = |tau: f64| inputs.at(VR_LOAD_TORQUE, t + tau);
            self.motor.step_with(h, drive, Shaft::Load(load));
        }
        self.setpoint = sp(h);
        let s = self.motor.state;
        if !(s.current.is_finite() && s.omega.is_finite() && s.integral.is_finite()) {
            return Err(StepFailure {
                time: t + h,
                message: format!("the motor state is not finite: {s:?}"),
            });
        }
        Ok(())
    }

    fn real(&mut self, vr: u32) -> f64 {
        match vr {
            VR_TORQUE if self.speed_input => self.motor.shaft_torque(),
            VR_TORQUE => self.motor.torque(),
            VR_SPEED => self.motor.state.omega / RPM,
            VR_CURRENT => self.motor.state.current,
            VR_VOLTAGE => self.motor.voltage(Drive::Speed(self.setpoint)),
            _ => f64::NAN,
        }
    }

    fn real_derivative(&mut self, _vr: u32, _order: i32) -> Option<f64> {
        None
    }

    /// Current, speed, controller integral and set-point, f64 each (the layer's codec).
    fn save_state(&self, out: &mut Vec<u8>) {
        let s = self.motor.state;
        Writer(out).f64s(&[s.current, s.omega, s.integral, self.setpoint]);
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let mut r = Reader::new(bytes);
        let state = MotorState {
            current: r.f64("motor current")?,
            omega: r.f64("motor speed")?,
            integral: r.f64("controller integral")?,
        };
        let setpoint = r.f64("speed set-point")?;
        r.finish("motor state")?;
        self.motor.state = state;
        self.setpoint = setpoint;
        Ok(())
    }
}
