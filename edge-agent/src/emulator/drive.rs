//! Four-motor differential (skid) drive emulation of the jackal.
//!
//! Kinematics after seed 001 eq. 6 (`kinematics::diff_drive`, shared with the twin): the wheels
//! turn at the speeds of the commanded twist, within the wheel speed limit; the base itself
//! moves with tyre slip (longitudinal, and a yaw skid that grows with lateral acceleration), so
//! its pose (the tracked ground truth in the drive telemetry) drifts from what eq. 6 says,
//! most in fast turns, as seed 001 observed. The robot localises itself at `fix_rate_hz` (an
//! AMCL-like fix of the true pose with Gaussian noise, `DriveState::fix`), which the twin fuses
//! with its dead reckoning.
//!
//! Injected faults (seed 001 Table 1; `severity` 0..=1 scales every effect, 0.1 is incipient):
//! * F1, early bearing wear of the front-left motor: extra friction current and a current
//!   ripple at the bearing's outer-race defect frequency `BPFO = n/2 (1 - d/D) f_r` (8 balls,
//!   `d/D = 0.25`: 3.0 times the motor shaft frequency).
//! * F2, a partly broken tooth of the front-right reducer's 20-tooth pinion: a current impulse
//!   once per pinion revolution, which puts sidebands `f_mesh +- f_r` around the gear-mesh
//!   frequency.
//! * F3, one phase of the rear-right motor driver open: two phases carry the torque, the
//!   current rises by up to half, with a ripple at twice the electrical frequency (4 pole
//!   pairs).
//! * F4, pressure loss of the left tyres: their rolling radius shrinks by up to 4 % (the base
//!   covers less ground on the left and yaws towards it) and their rolling resistance grows by
//!   up to 80 % (more current on the left motors).
//! * F5, intermittent signal loss of the rear-left encoder: bursts of 2-6 control ticks (each
//!   tick starts one with probability `0.2 severity`) in which its count freezes and its speed
//!   reads zero.
//!
//! Bench conditions (`FaultCommand::condition`): a payload adds to the mass in every force
//! below; on a slope rising along the world x axis the robot climbs the grade
//! `atan(tan(slope) cos(heading))`, which adds `m g sin(grade)` to the traction force and
//! scales the rolling resistance's normal force by `cos(grade)`.
//!
//! Telemetry samples at the control rate, so frequencies above its Nyquist limit appear
//! aliased, as they would on a real controller sampling at that rate. The base follows its commanded twist
//! within acceleration limits. Per wheel, the traction force is the share of
//! `m a + C_rr m g` plus the skid-steer scrub force of turning (`mu_t m g L / (4 H)`, opposite on
//! the two sides); the motor current is `tau_motor / K_t + I_0` with
//! `tau_motor = F r / (G eta)`, and the terminal voltage `K_e omega_motor + I R`.

use protocol::messages::command::DriveFault;
use protocol::messages::telemetry::{MotorState, Pose2D, PoseFix, Twist};
use protocol::robots::MobileBaseSpec;
use rand::Rng;
use rand_distr::{Distribution, Normal};

const GRAVITY: f64 = 9.81;

/// Physics parameters of the emulated drive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveParams {
    /// Payload carried, kg.
    pub payload_kg: f64,
    /// Rolling-resistance coefficient.
    pub rolling_resistance: f64,
    /// Skid-steer turning-resistance coefficient.
    pub turn_resistance: f64,
    /// Gearbox efficiency.
    pub gear_efficiency: f64,
    /// Motor torque constant, N·m/A (= back-EMF constant, V·s/rad).
    pub k_t: f64,
    /// Winding resistance, ohm.
    pub winding_ohm: f64,
    /// No-load current, A.
    pub no_load_a: f64,
    /// Supply voltage, V.
    pub supply_v: f64,
    /// Encoder counts per motor revolution (after quadrature).
    pub encoder_cpr: f64,
    /// Yaw acceleration limit, rad/s².
    pub max_yaw_acceleration: f64,
    /// Standard deviation of the current reading, A.
    pub current_noise_a: f64,
    /// Standard deviation of the voltage reading, V.
    pub voltage_noise_v: f64,
    /// Longitudinal tyre slip: the base moves this fraction less than its wheels roll.
    pub slip_longitudinal: f64,
    /// Skid in turns: the base yaws this fraction less than the wheels' kinematic yaw rate per
    /// m/s² of lateral acceleration (`|v omega|`), at most half.
    pub slip_yaw_per_m_s2: f64,
    /// Localisation fixes per second (0: none).
    pub fix_rate_hz: f64,
    /// A fix's position noise (standard deviation per axis), m.
    pub fix_sigma_xy_m: f64,
    /// A fix's heading noise (standard deviation), rad.
    pub fix_sigma_heading_rad: f64,
}

impl Default for DriveParams {
    fn default() -> Self {
        Self {
            payload_kg: 0.0,
            rolling_resistance: 0.03,
            turn_resistance: 0.25,
            gear_efficiency: 0.85,
            k_t: 0.066,
            winding_ohm: 0.3,
            no_load_a: 0.3,
            supply_v: 24.0,
            encoder_cpr: 4096.0,
            max_yaw_acceleration: 6.0,
            current_noise_a: 0.02,
            voltage_noise_v: 0.05,
            slip_longitudinal: 0.002,
            slip_yaw_per_m_s2: 0.03,
            // An AMCL-like localisation on a mapped floor: 5 Hz, 2 cm, 0.6 degrees.
            fix_rate_hz: 5.0,
            fix_sigma_xy_m: 0.02,
            fix_sigma_heading_rad: 0.01,
        }
    }
}

/// The emulated drive.
#[derive(Debug, Clone)]
pub struct DriveEmulator {
    base: MobileBaseSpec,
    drive: kinematics::diff_drive::DiffDrive,
    params: DriveParams,
    command: Twist,
    command_expires_s: f64,
    clock_s: f64,
    twist: Twist,
    accel: (f64, f64),
    pose: Pose2D,
    motor_angle: [f64; 4],
    command_stamp_ns: Option<u64>,
    fault: DriveFault,
    severity: f64,
    /// Ground slope (rad), rising along the world x axis.
    slope_rad: f64,
    /// Ticks of encoder signal loss left (F5).
    dropout: u32,
    frozen_count: i64,
    /// Clock time of the next localisation fix, s.
    next_fix_s: f64,
}

/// One drive reading.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveReading {
    /// Motors: `front_left`, `rear_left`, `front_right`, `rear_right`.
    pub motors: Vec<MotorState>,
    /// Pose.
    pub pose: Pose2D,
    /// Twist.
    pub twist: Twist,
    /// Wheel speeds (rad/s) in joint order.
    pub wheel_speeds: [f64; 4],
    /// Emission stamp of the twist command in effect.
    pub command_stamp_ns: Option<u64>,
    /// The localisation fix taken in this step, if one was.
    pub fix: Option<PoseFix>,
}

impl DriveEmulator {
    /// A base at rest at `pose`.
    #[must_use]
    pub fn new(base: MobileBaseSpec, params: DriveParams, pose: Pose2D) -> Self {
        Self {
            drive: kinematics::diff_drive::DiffDrive::new(
                &base,
                base.max_speed_m_s / base.wheel_radius_m,
            ),
            base,
            params,
            command: Twist::default(),
            command_expires_s: 0.0,
            clock_s: 0.0,
            twist: Twist::default(),
            accel: (0.0, 0.0),
            pose,
            motor_angle: [0.0; 4],
            command_stamp_ns: None,
            fault: DriveFault::F0,
            severity: 0.0,
            slope_rad: 0.0,
            dropout: 0,
            frozen_count: 0,
            next_fix_s: 0.0,
        }
    }

    /// Injects a drive fault (`F0` clears it) at `severity` in `0..=1`.
    pub fn set_fault(&mut self, fault: DriveFault, severity: f64) {
        self.fault = fault;
        self.severity = if fault == DriveFault::F0 {
            0.0
        } else {
            severity.clamp(0.0, 1.0)
        };
        self.dropout = 0;
    }

    /// Sets the bench condition: the payload carried (kg) and the ground slope (degrees).
    pub fn set_condition(&mut self, payload_kg: f64, slope_deg: f64) {
        self.params.payload_kg = payload_kg.max(0.0);
        self.slope_rad = slope_deg.to_radians();
    }

    /// The bench condition: payload (kg) and slope (degrees).
    #[must_use]
    pub fn condition(&self) -> (f64, f64) {
        (self.params.payload_kg, self.slope_rad.to_degrees())
    }

    /// The injected fault and its severity.
    #[must_use]
    pub fn fault(&self) -> (DriveFault, f64) {
        (self.fault, self.severity)
    }

    /// Remembers the emission stamp of the twist command in effect (echoed in readings, so the
    /// twin can measure command-to-mirror latency).
    pub fn set_command_stamp(&mut self, stamp_ns: u64) {
        self.command_stamp_ns = Some(stamp_ns);
    }

    /// Commands a twist, held for `timeout_s` unless a newer one arrives.
    pub fn command(&mut self, linear: f64, angular: f64, timeout_s: f64) {
        let wanted = Twist {
            linear: linear.clamp(-self.base.max_speed_m_s, self.base.max_speed_m_s),
            angular: angular.clamp(-self.base.max_yaw_rate_rad_s, self.base.max_yaw_rate_rad_s),
        };
        // Within the wheel speed limit, keeping the commanded curvature.
        let (l, r, _) = self.drive.inverse_limited(wanted);
        self.command = self.drive.forward(l, r);
        self.command_expires_s = self.clock_s + timeout_s;
    }

    /// Stops the base at once (e-stop: motors short-braked).
    pub fn halt(&mut self) {
        self.command = Twist::default();
        self.twist = Twist::default();
        self.accel = (0.0, 0.0);
    }

    /// Wheel speeds (left, right), rad/s, for a body twist.
    #[must_use]
    pub fn wheel_speeds(&self, twist: Twist) -> (f64, f64) {
        self.drive.inverse(twist)
    }

    /// Advances by `dt` and returns a reading.
    pub fn step(&mut self, dt: f64, rng: &mut impl Rng) -> DriveReading {
        self.clock_s += dt;
        let target = if self.clock_s > self.command_expires_s {
            Twist::default()
        } else {
            self.command
        };
        let p = self.params;
        let max_dv = self.base.max_acceleration_m_s2 * dt;
        let max_dw = p.max_yaw_acceleration * dt;
        let dv = (target.linear - self.twist.linear).clamp(-max_dv, max_dv);
        let dw = (target.angular - self.twist.angular).clamp(-max_dw, max_dw);
        self.accel = (dv / dt, dw / dt);
        let v_mid = self.twist.linear + dv / 2.0;
        let w_mid = self.twist.angular + dw / 2.0;
        self.twist.linear += dv;
        self.twist.angular += dw;
        self.move_base(v_mid, w_mid, dt);
        // F5: intermittent encoder signal loss on the rear-left motor.
        if self.fault == DriveFault::F5
            && self.dropout == 0
            && rng.random::<f64>() < 0.2 * self.severity
        {
            self.dropout = rng.random_range(2..=6);
        }

        let (wl, wr) = self.wheel_speeds(self.twist);
        let wheel_speeds = [wl, wl, wr, wr];
        let mass = self.base.mass_kg + p.payload_kg;
        let r = self.base.wheel_radius_m;
        let g = self.base.gear_ratio;
        // Per-wheel longitudinal force: acceleration and rolling resistance shared by four
        // wheels; the yaw acceleration and the skid scrub moment as opposite forces per side.
        let inertia_yaw =
            mass * (self.base.length_mm.powi(2) + self.base.width_mm.powi(2)) / 12.0e6;
        let scrub_moment = p.turn_resistance * mass * GRAVITY * (self.base.length_mm / 1000.0)
            / 4.0
            * (self.twist.angular / 0.2).tanh();
        let yaw_moment = inertia_yaw * self.accel.1 + scrub_moment;
        let side_force = yaw_moment / self.base.track_m / 2.0; // per wheel, + on the right
                                                               // The grade climbed along the heading on the slope, and its force per wheel.
        let grade = (self.slope_rad.tan() * self.pose.heading.cos()).atan();
        let grade_force = mass * GRAVITY * grade.sin() / 4.0;
        let noise_i = Normal::new(0.0, p.current_noise_a.max(0.0)).ok();
        let noise_v = Normal::new(0.0, p.voltage_noise_v.max(0.0)).ok();
        let mut motors = Vec::with_capacity(4);
        for (i, name) in self.base.motors.iter().enumerate().take(4) {
            let w = wheel_speeds[i];
            let mut rolling =
                p.rolling_resistance * mass * GRAVITY * grade.cos() / 4.0 * (w / 0.5).tanh();
            if self.fault == DriveFault::F4 && i < 2 {
                rolling *= 1.0 + F4_ROLLING_GAIN * self.severity;
            }
            let side = if i < 2 { -side_force } else { side_force };
            let force = mass * self.accel.0 / 4.0 + rolling + side + grade_force;
            let torque_motor = force * r / (g * p.gear_efficiency);
            let omega_motor = w * g;
            let mut current = torque_motor / p.k_t + p.no_load_a * (omega_motor / 10.0).tanh();
            current += self.fault_current(i, current, self.motor_angle[i], omega_motor);
            let voltage =
                (p.k_t * omega_motor + current * p.winding_ohm).clamp(-p.supply_v, p.supply_v);
            self.motor_angle[i] += omega_motor * dt;
            let mut counts =
                (self.motor_angle[i] / std::f64::consts::TAU * p.encoder_cpr).round() as i64;
            let mut speed_reading = w;
            if i == 1 && self.fault == DriveFault::F5 {
                if self.dropout > 0 {
                    counts = self.frozen_count;
                    speed_reading = 0.0;
                } else {
                    self.frozen_count = counts;
                }
            }
            motors.push(MotorState {
                name: name.clone(),
                current_a: current + noise_i.map_or(0.0, |n| n.sample(rng)),
                voltage_v: voltage + noise_v.map_or(0.0, |n| n.sample(rng)),
                wheel_speed_rad_s: speed_reading,
                encoder_count: counts,
            });
        }
        self.dropout = self.dropout.saturating_sub(1);
        DriveReading {
            motors,
            pose: self.pose,
            twist: self.twist,
            wheel_speeds,
            command_stamp_ns: self.command_stamp_ns,
            fix: self.fix(rng),
        }
    }
}

impl DriveEmulator {
    /// Moves the base by the twist the wheels roll at, with the tyres' slip (and F4's soft
    /// tyres) over `dt`.
    fn move_base(&mut self, v_mid: f64, w_mid: f64, dt: f64) {
        // The wheels roll at the kinematic speeds of the twist (seed 001 eq. 6); the base moves
        // with the tyres' slip: a little less forward, and less yaw the harder it turns.
        let yaw_slip = (self.params.slip_yaw_per_m_s2 * (v_mid * w_mid).abs()).min(0.5);
        // F4: the soft left tyres roll on a smaller radius, so the left side covers less
        // ground than its wheel speed says and the base yaws towards it.
        let (v_eff, w_eff) = if self.fault == DriveFault::F4 {
            let eps = F4_RADIUS_LOSS * self.severity;
            let half = self.base.track_m / 2.0;
            let (vl, vr) = (v_mid - w_mid * half, v_mid + w_mid * half);
            let vl = vl * (1.0 - eps);
            (f64::midpoint(vl, vr), (vr - vl) / self.base.track_m)
        } else {
            (v_mid, w_mid)
        };
        self.pose = kinematics::diff_drive::integrate(
            self.pose,
            Twist {
                linear: v_eff * (1.0 - self.params.slip_longitudinal),
                angular: w_eff * (1.0 - yaw_slip),
            },
            dt,
        );
    }

    /// A localisation fix of the true pose when one is due: Gaussian noise of the stated
    /// standard deviations, at `fix_rate_hz`.
    fn fix(&mut self, rng: &mut impl Rng) -> Option<PoseFix> {
        let p = &self.params;
        if p.fix_rate_hz <= 0.0 || self.clock_s < self.next_fix_s {
            return None;
        }
        self.next_fix_s = self.clock_s + 1.0 / p.fix_rate_hz;
        let xy = Normal::new(0.0, p.fix_sigma_xy_m).ok()?;
        let h = Normal::new(0.0, p.fix_sigma_heading_rad).ok()?;
        Some(PoseFix {
            pose: Pose2D {
                x: self.pose.x + xy.sample(rng),
                y: self.pose.y + xy.sample(rng),
                heading: kinematics::diff_drive::wrap_angle(self.pose.heading + h.sample(rng)),
            },
            sigma_xy_m: p.fix_sigma_xy_m,
            sigma_heading_rad: p.fix_sigma_heading_rad,
        })
    }

    /// The extra current of motor `i` under the injected fault, A (see the module doc).
    fn fault_current(&self, i: usize, current: f64, angle: f64, omega_motor: f64) -> f64 {
        let s = self.severity;
        if s <= 0.0 {
            return 0.0;
        }
        match (self.fault, i) {
            // F1, front-left bearing: friction and the outer-race defect frequency
            // BPFO = n/2 (1 - d/D) f_r = 3.0 f_r (8 balls, d/D = 0.25) in the current.
            (DriveFault::F1, 0) => {
                s * (F1_FRICTION_A * omega_motor.signum()
                    + F1_RIPPLE_A * (BPFO_ORDER * angle).sin())
            }
            // F2, front-right reducer: the broken tooth of the 20-tooth pinion hits once per
            // pinion revolution (sidebands f_mesh +- f_r around the gear-mesh frequency).
            (DriveFault::F2, 2) => {
                let phase = (angle / std::f64::consts::TAU).rem_euclid(1.0);
                s * F2_IMPULSE_A
                    * (-((phase - 0.5) / 0.04).powi(2) / 2.0).exp()
                    * omega_motor.signum()
            }
            // F3, rear-right driver with one phase open: two phases carry the torque (the
            // current rises by half) with a ripple at twice the electrical frequency (4 pole
            // pairs: 8 f_r).
            (DriveFault::F3, 3) => {
                s * current.abs().max(0.2)
                    * (0.5 + 0.4 * (2.0 * POLE_PAIRS * angle).sin().abs())
                    * current.signum()
            }
            _ => 0.0,
        }
    }
}

/// F1: extra bearing friction at full severity, A.
const F1_FRICTION_A: f64 = 0.12;
/// F1: current ripple at the bearing defect frequency at full severity, A.
const F1_RIPPLE_A: f64 = 0.15;
/// F1: the outer-race defect frequency in orders of the motor shaft speed.
const BPFO_ORDER: f64 = 3.0;
/// F2: the broken tooth's current impulse at full severity, A.
const F2_IMPULSE_A: f64 = 0.5;
/// F3: motor pole pairs.
const POLE_PAIRS: f64 = 4.0;
/// F4: the left tyres' rolling-radius loss at full severity.
const F4_RADIUS_LOSS: f64 = 0.04;
/// F4: the left tyres' extra rolling resistance at full severity (fraction).
const F4_ROLLING_GAIN: f64 = 0.8;

pub use kinematics::diff_drive::wrap_angle;

#[cfg(test)]
mod tests {
    use super::*;

    fn run_with(fault: DriveFault, severity: f64) -> (Vec<DriveReading>, Pose2D) {
        let d = protocol::RobotKind::Jackal.description();
        let base = d.mobile_base.clone().unwrap();
        let mut e = DriveEmulator::new(base, DriveParams::default(), Pose2D::default());
        e.set_fault(fault, severity);
        e.command(0.5, 0.0, 100.0);
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let readings: Vec<DriveReading> = (0..1000).map(|_| e.step(0.002, &mut rng)).collect();
        let pose = readings.last().unwrap().pose;
        (readings, pose)
    }

    fn rms_current(r: &[DriveReading], motor: usize) -> f64 {
        let tail = &r[500..];
        (tail
            .iter()
            .map(|x| x.motors[motor].current_a.powi(2))
            .sum::<f64>()
            / tail.len() as f64)
            .sqrt()
    }

    #[test]
    fn each_fault_leaves_its_signature() {
        let (normal, p0) = run_with(DriveFault::F0, 0.0);
        let (f1, _) = run_with(DriveFault::F1, 1.0);
        assert!(rms_current(&f1, 0) > rms_current(&normal, 0) + 0.05);
        let (f2, _) = run_with(DriveFault::F2, 1.0);
        let peak = |r: &[DriveReading], m: usize| {
            r[500..]
                .iter()
                .map(|x| x.motors[m].current_a)
                .fold(f64::MIN, f64::max)
        };
        assert!(peak(&f2, 2) > peak(&normal, 2) + 0.2);
        let (f3, _) = run_with(DriveFault::F3, 1.0);
        assert!(rms_current(&f3, 3) > 1.3 * rms_current(&normal, 3));
        let (f4, p4) = run_with(DriveFault::F4, 1.0);
        assert!(p4.heading > p0.heading + 0.005, "{p4:?} vs {p0:?}");
        assert!(rms_current(&f4, 0) > rms_current(&normal, 0));
        let (f5, _) = run_with(DriveFault::F5, 1.0);
        let zeros = |r: &[DriveReading]| {
            r.iter()
                .filter(|x| x.motors[1].wheel_speed_rad_s == 0.0)
                .count()
        };
        assert!(
            zeros(&f5) > 50 && zeros(&normal) < 5,
            "{} {}",
            zeros(&f5),
            zeros(&normal)
        );
    }
    use protocol::RobotKind;
    use rand::SeedableRng;

    fn drive() -> DriveEmulator {
        let base = RobotKind::Jackal.description().mobile_base.clone().unwrap();
        DriveEmulator::new(base, DriveParams::default(), Pose2D::default())
    }

    #[test]
    fn straight_line_matches_the_kinematics() {
        let mut d = drive();
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        d.command(0.5, 0.0, 100.0);
        let mut r = d.step(0.01, &mut rng);
        for _ in 0..1000 {
            r = d.step(0.01, &mut rng);
        }
        // 10 s at 0.5 m/s after a 0.25 s ramp.
        assert!(
            (r.pose.x - (0.5 * 10.01 - 0.5 * 0.25 * 0.5)).abs() < 0.02,
            "{}",
            r.pose.x
        );
        let (wl, wr) = (r.wheel_speeds[0], r.wheel_speeds[2]);
        let v = 0.098 / 2.0 * (wl + wr);
        assert!((v - 0.5).abs() < 1e-9);
        assert!(r.motors.iter().all(|m| m.current_a > 0.0));
    }

    #[test]
    fn turning_on_the_spot_costs_current_and_watchdog_stops() {
        let mut d = drive();
        let mut rng = rand::rngs::StdRng::seed_from_u64(4);
        d.command(0.0, 1.0, 0.5);
        let mut r = d.step(0.01, &mut rng);
        for _ in 0..40 {
            r = d.step(0.01, &mut rng);
        }
        assert!(r.twist.angular > 0.9);
        assert!(r.motors[0].wheel_speed_rad_s < 0.0 && r.motors[2].wheel_speed_rad_s > 0.0);
        assert!(r.motors[2].current_a > 1.0, "{}", r.motors[2].current_a);
        for _ in 0..200 {
            r = d.step(0.01, &mut rng);
        }
        assert!(r.twist.angular.abs() < 1e-9, "watchdog stops the base");
    }

    #[test]
    fn load_and_slope_raise_the_current_uphill_and_lower_it_downhill() {
        let mean_current = |payload: f64, slope: f64, heading: f64| {
            let base = RobotKind::Jackal.description().mobile_base.clone().unwrap();
            let start = Pose2D {
                heading,
                ..Pose2D::default()
            };
            let mut d = DriveEmulator::new(base, DriveParams::default(), start);
            d.set_condition(payload, slope);
            assert_eq!(d.condition(), (payload, slope));
            let mut rng = rand::rngs::StdRng::seed_from_u64(5);
            d.command(0.5, 0.0, 100.0);
            let r: Vec<DriveReading> = (0..300).map(|_| d.step(0.01, &mut rng)).collect();
            r[100..]
                .iter()
                .map(|x| x.motors.iter().map(|m| m.current_a).sum::<f64>())
                .sum::<f64>()
                / 200.0
        };
        let flat = mean_current(0.0, 0.0, 0.0);
        let loaded = mean_current(15.0, 0.0, 0.0);
        let up = mean_current(0.0, 10.0, 0.0);
        let down = mean_current(0.0, 10.0, std::f64::consts::PI);
        let across = mean_current(0.0, 10.0, std::f64::consts::FRAC_PI_2);
        // +15 kg on 17 kg: the rolling-resistance share of the current (not the no-load
        // current) grows by 15/17.
        assert!(loaded > flat * 1.2, "{loaded} vs {flat}");
        assert!(up > 2.0 * flat, "{up} vs {flat}");
        assert!(down < 0.0, "downhill the motors brake: {down}");
        assert!((across - flat).abs() < 0.1 * flat, "{across} vs {flat}");
    }

    #[test]
    fn wraps_angles() {
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-12);
    }
}
