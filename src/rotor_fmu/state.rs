//! The rotor's dynamic state ([`SimState`]) as bytes, through the layer's one codec
//! (`fmi/bytes.rs`): bit-identical round trip, every size and field checked.
//!
//! Layout, little endian: tag `"HGRS"`, version u32 = 5, DOF count n u64, reduced
//! coordinates r u64; f64 time, driver_angle, last_step, torque, speed, torque_rate,
//! speed_rate, load_torque, load_torque_rate; u64 steps; f64 gyro_speed, mesh_force_peak;
//! u64 contact state (0 drive flank, 1 separated, 2 back flank); f64 flank_time,
//! flank_span; then q, q̇, q̈ (n f64 each) and the reduced η, η̇, η̈ (r each, r = 0 without a modal
//! reduction). Version 3 added the load torque and its rate (drive modes); the speed and
//! its rate are states of the torque-driven mode. Version 4 added the tooth-force peak of
//! the last communication step (`mesh.force_peak`, `gear.dynamic_factor`). Version 5 added
//! the mesh's contact state and the flank-contact time of the last communication step
//! (`mesh.backlash`, `mesh.contact`).

use crate::gear::backlash::ContactState;
use crate::simulation::{Inputs, SimState};
use fmi_export::bytes::{Reader, Writer};

/// Format tag and version of the encoded state.
const STATE_TAG: [u8; 4] = *b"HGRS";
const STATE_VERSION: u32 = 5;
/// Header: tag, version, n, r.
pub(super) const STATE_HEADER: usize = 4 + 4 + 8 + 8;
/// The scalars after the header (the step count among them).
const STATE_SCALARS: usize = 15;

/// Size in bytes of the encoded state of an `n`-DOF model with `r` reduced coordinates.
pub fn encoded_state_len(n: usize, r: usize) -> usize {
    STATE_HEADER + 8 * (STATE_SCALARS + 3 * n + 3 * r)
}

/// Appends `state` in the FMU's binary form (module docs).
pub fn encode_state(state: &SimState, out: &mut Vec<u8>) {
    // Exhaustive destructuring: a new SimState field does not compile until it is encoded.
    let SimState {
        time,
        q,
        qd,
        qdd,
        driver_angle,
        inputs,
        steps,
        last_step,
        modal,
        gyro_speed,
        mesh_force_peak,
        contact,
        flank_time,
        flank_span,
    } = state;
    let n = q.len();
    let r = modal.len() / 3;
    out.reserve(encoded_state_len(n, r));
    let mut w = Writer(out);
    w.bytes(&STATE_TAG);
    w.u32(STATE_VERSION);
    w.u64(n as u64);
    w.u64(r as u64);
    for x in [
        *time,
        *driver_angle,
        *last_step,
        inputs.torque,
        inputs.speed,
        inputs.torque_rate,
        inputs.speed_rate,
        inputs.load_torque,
        inputs.load_torque_rate,
    ] {
        w.f64(x);
    }
    w.u64(*steps);
    w.f64(*gyro_speed);
    w.f64(*mesh_force_peak);
    w.u64(u64::from(contact.code()));
    w.f64(*flank_time);
    w.f64(*flank_span);
    for v in [q, qd, qdd, modal] {
        w.f64s(v);
    }
}

/// Decodes [`encode_state`]'s bytes of an `n`-DOF model with `r` reduced coordinates;
/// wrong tag, version, DOF count, reduction or size is an error naming what differs.
pub fn decode_state(bytes: &[u8], n: usize, r: usize) -> Result<SimState, String> {
    let expected = encoded_state_len(n, r);
    if bytes.len() < STATE_HEADER {
        return Err(format!(
            "rotor state has {} bytes, expected {expected}",
            bytes.len()
        ));
    }
    let mut b = Reader::new(bytes);
    if b.take(4, "tag")? != STATE_TAG {
        return Err("rotor state: bad tag (not a HelicalGearRotor state)".into());
    }
    let version = b.u32("version")?;
    if version != STATE_VERSION {
        return Err(format!(
            "rotor state version {version}, this FMU reads version {STATE_VERSION}"
        ));
    }
    let dofs = b.u64("DOF count")?;
    if dofs != n as u64 {
        return Err(format!(
            "rotor state of a {dofs}-DOF model, this model has {n} DOF"
        ));
    }
    let reduced = b.u64("reduced coordinates")?;
    if reduced != r as u64 {
        return Err(format!(
            "rotor state with {reduced} reduced coordinates, this model has {r} \
             (solver.reduction differs)"
        ));
    }
    if bytes.len() != expected {
        return Err(format!(
            "rotor state has {} bytes, expected {expected} for {n} DOF",
            bytes.len()
        ));
    }
    let mut scalars = [0.0; 9];
    for (k, x) in scalars.iter_mut().enumerate() {
        *x = finite(b.f64("scalar")?, k)?;
    }
    let [
        time,
        driver_angle,
        last_step,
        torque,
        speed,
        torque_rate,
        speed_rate,
        load_torque,
        load_torque_rate,
    ] = scalars;
    let steps = b.u64("step count")?;
    let gyro_speed = finite(b.f64("gyro speed")?, 10)?;
    let mesh_force_peak = finite(b.f64("tooth force peak")?, 11)?;
    let code = b.u64("contact state")?;
    let contact = u8::try_from(code)
        .ok()
        .and_then(ContactState::from_code)
        .ok_or_else(|| format!("rotor state: contact state {code} is not 0, 1 or 2"))?;
    let flank_time = finite(b.f64("flank-contact time")?, 13)?;
    let flank_span = finite(b.f64("flank-contact span")?, 14)?;
    let state = SimState {
        time,
        driver_angle,
        last_step,
        inputs: Inputs {
            torque,
            speed,
            torque_rate,
            speed_rate,
            load_torque,
            load_torque_rate,
        },
        steps,
        q: b.f64s(n, "q")?,
        qd: b.f64s(n, "qd")?,
        qdd: b.f64s(n, "qdd")?,
        modal: b.f64s(3 * r, "modal coordinates")?,
        gyro_speed,
        mesh_force_peak,
        contact,
        flank_time,
        flank_span,
    };
    b.finish("rotor state")?;
    Ok(state)
}

/// Scalar `k` of the state, which must be finite.
fn finite(x: f64, k: usize) -> Result<f64, String> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("rotor state: scalar {k} is not finite"))
    }
}
