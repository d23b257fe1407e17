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
//! Injected faults (seed 001 Table 1; `severity` 0..=1 scales every effect, 0.1 is incipient).
//! Each hits one motor: on the test bench the episode names it (`BenchEpisode::motor`), else
//! the motor of Table 1's description below. On the bench a fault also starts at the episode's
//! onset, and the intermittent ones (F3, F5) come and go in bursts (`BenchEpisode::duty`).
//! * F1, early bearing wear (front-left): extra friction current and a current ripple at the
//!   bearing's outer-race defect frequency `BPFO = n/2 (1 - d/D) f_r` (8 balls, `d/D = 0.25`:
//!   3.0 times the motor shaft frequency).
//! * F2, a partly broken tooth of the reducer's 20-tooth pinion (front-right): a current
//!   impulse once per pinion revolution, which puts sidebands `f_mesh +- f_r` around the
//!   gear-mesh frequency.
//! * F3, one phase of the motor driver open (rear-right): two phases carry the torque, the
//!   current rises by up to half, with a ripple at twice the electrical frequency (4 pole
//!   pairs); a loose connection, so it is intermittent.
//! * F4, pressure loss of one tyre (front-left): its rolling radius shrinks by up to 4 % (its
//!   side covers less ground, the base yaws towards it), its rolling resistance grows by up to
//!   80 %, and, turning as fast as its sidemate on a smaller radius, it is dragged by the
//!   chassis: its motor brakes and its sidemate's pushes harder (skid-steer wind-up).
//! * F5, intermittent signal loss of one encoder (rear-left): in bursts, a share of its edges
//!   (20 % incipient, all at full severity) is lost, so its count falls behind and the speed
//!   read from it is low.
//!
//! Sensors, as a motor controller's: the current through a 12-bit converter over +-10 A
//! (4.9 mA steps) with noise, the PWM ripple aliased by the 50 Hz sampling, an offset and a gain
//! error; the terminal voltage through a 12-bit converter over +-50 V with noise and an offset;
//! the wheel speed from the encoder count's change over the tick (quantised to one count).
//!
//! Run-to-run variation: every robot is a unit of its own (motor constants, winding resistance,
//! no-load current and gearbox efficiency within their tolerances, drawn from the agent's seed),
//! and every bench episode draws the floor's rolling resistance, the motors' temperature
//! (winding resistance, magnet strength, grease friction), the battery voltage (PWM ripple), an
//! extra payload, the sensors' offsets and gains and the robot's heading. These move every signal
//! more than an incipient fault does.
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

use protocol::messages::command::{BenchEpisode, DriveFault};
use protocol::messages::telemetry::{BenchTick, MotorState, Pose2D, PoseFix, Twist};
use protocol::robots::MobileBaseSpec;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal};

const GRAVITY: f64 = 9.81;

mod faults;
#[cfg(test)]
mod tests;
mod units;

pub use faults::table1_motor;
use faults::{fault_current, Presence, F4_RADIUS_LOSS, F4_ROLLING_GAIN};
use units::{quantise, Environment, MotorUnit};

/// Physics parameters of the emulated drive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveParams {
    /// Payload carried, kg.
    pub payload_kg: f64,
    /// Rolling-resistance coefficient (nominal; a bench episode draws the floor's).
    pub rolling_resistance: f64,
    /// Skid-steer turning-resistance coefficient.
    pub turn_resistance: f64,
    /// Gearbox efficiency (nominal).
    pub gear_efficiency: f64,
    /// Motor torque constant, N·m/A (= back-EMF constant, V·s/rad), nominal at 25 °C.
    pub k_t: f64,
    /// Winding resistance, ohm, nominal at 25 °C.
    pub winding_ohm: f64,
    /// No-load current, A, nominal at 25 °C.
    pub no_load_a: f64,
    /// Supply voltage, V (nominal; a bench episode draws the battery's).
    pub supply_v: f64,
    /// Encoder counts per motor revolution (after quadrature).
    pub encoder_cpr: f64,
    /// Yaw acceleration limit, rad/s².
    pub max_yaw_acceleration: f64,
    /// Standard deviation of the current reading's noise, A.
    pub current_noise_a: f64,
    /// The current converter's step, A (12 bits over +-10 A).
    pub current_lsb_a: f64,
    /// Amplitude of the PWM ripple in the current reading at the nominal supply, A.
    pub pwm_ripple_a: f64,
    /// Standard deviation of the voltage reading's noise, V.
    pub voltage_noise_v: f64,
    /// The voltage converter's step, V (12 bits over +-50 V).
    pub voltage_lsb_v: f64,
    /// Draw the robot's unit tolerances and each episode's variation (false: the nominal
    /// robot, no sensor offsets; for tests of the physics alone).
    pub variation: bool,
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
            current_lsb_a: 20.0 / 4096.0,
            pwm_ripple_a: 0.03,
            voltage_noise_v: 0.05,
            voltage_lsb_v: 100.0 / 4096.0,
            variation: true,
            slip_longitudinal: 0.002,
            slip_yaw_per_m_s2: 0.03,
            // An AMCL-like localisation on a mapped floor: 5 Hz, 2 cm, 0.6 degrees.
            fix_rate_hz: 5.0,
            fix_sigma_xy_m: 0.02,
            fix_sigma_heading_rad: 0.01,
        }
    }
}

/// A running bench episode.
#[derive(Debug, Clone)]
struct Episode {
    spec: BenchEpisode,
    rng: StdRng,
    clock_s: f64,
    ticks: u64,
    /// The episode drives `spec`'s motion until a twist command takes over.
    driving: bool,
}

/// The emulated drive.
#[derive(Debug, Clone)]
pub struct DriveEmulator {
    base: MobileBaseSpec,
    drive: kinematics::diff_drive::DiffDrive,
    params: DriveParams,
    unit: [MotorUnit; 4],
    env: Environment,
    command: Twist,
    command_expires_s: f64,
    clock_s: f64,
    twist: Twist,
    accel: (f64, f64),
    pose: Pose2D,
    motor_angle: [f64; 4],
    /// Encoder counts as read (F5 loses some).
    counts: [i64; 4],
    /// F5's lost edges, fractional part carried.
    lost: f64,
    command_stamp_ns: Option<u64>,
    fault: DriveFault,
    severity: f64,
    fault_motor: usize,
    presence: Presence,
    /// Ground slope (rad), rising along the world x axis.
    slope_rad: f64,
    /// Clock time of the next localisation fix, s.
    next_fix_s: f64,
    episode: Option<Episode>,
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
    /// The bench episode and its tick, while one runs.
    pub bench: Option<BenchTick>,
}

impl DriveEmulator {
    /// A nominal base at rest at `pose` (see [`DriveEmulator::vary_unit`]).
    #[must_use]
    pub fn new(base: MobileBaseSpec, params: DriveParams, pose: Pose2D) -> Self {
        Self {
            drive: kinematics::diff_drive::DiffDrive::new(
                &base,
                base.max_speed_m_s / base.wheel_radius_m,
            ),
            base,
            params,
            unit: [MotorUnit::NOMINAL; 4],
            env: Environment::nominal(&params),
            command: Twist::default(),
            command_expires_s: 0.0,
            clock_s: 0.0,
            twist: Twist::default(),
            accel: (0.0, 0.0),
            pose,
            motor_angle: [0.0; 4],
            counts: [0; 4],
            lost: 0.0,
            command_stamp_ns: None,
            fault: DriveFault::F0,
            severity: 0.0,
            fault_motor: 0,
            presence: Presence::always(),
            slope_rad: 0.0,
            next_fix_s: 0.0,
            episode: None,
        }
    }

    /// Makes this robot a unit of its own: its motors' constants within their tolerances (torque
    /// constant +-3 %, winding +-5 %, no-load current +-15 %, gearbox efficiency +-2 %) and
    /// a first environment, drawn from `rng` (nothing when `variation` is off).
    pub fn vary_unit(&mut self, rng: &mut impl Rng) {
        if !self.params.variation {
            return;
        }
        for u in &mut self.unit {
            let mut n = |sd: f64| 1.0 + Normal::new(0.0, sd).map_or(0.0, |d| d.sample(rng));
            *u = MotorUnit {
                k_t: n(0.015),
                winding: n(0.025),
                no_load: n(0.075),
                efficiency: n(0.01),
            };
        }
        self.env = Environment::draw(&self.params, rng);
    }

    /// Injects a drive fault (`F0` clears it) at `severity` in `0..=1`, on its Table 1 motor,
    /// present at once (F5 in bursts a third of the time). Ends a bench episode.
    pub fn set_fault(&mut self, fault: DriveFault, severity: f64) {
        self.fault = fault;
        self.severity = if fault == DriveFault::F0 {
            0.0
        } else {
            severity.clamp(0.0, 1.0)
        };
        self.fault_motor = table1_motor(fault);
        self.presence = Presence {
            duty: if fault == DriveFault::F5 { 0.3 } else { 1.0 },
            ..Presence::always()
        };
        // An episode driving by itself stops with it.
        if self.episode.take().is_some_and(|e| e.driving) {
            self.command = Twist::default();
            self.command_expires_s = 0.0;
        }
    }

    /// Starts a bench episode: the fault on the episode's motor from its onset, the physics
    /// restarted from the episode's seed (environment, heading, motor angles, noise), the base
    /// already at the episode's initial speed and driving its motion by itself.
    pub fn start_episode(&mut self, fault: DriveFault, severity: f64, spec: BenchEpisode) {
        self.set_fault(fault, severity);
        let mut rng = StdRng::seed_from_u64(spec.seed);
        self.env = Environment::draw(&self.params, &mut rng);
        self.fault_motor = usize::from(spec.motor.min(3));
        self.presence = Presence {
            onset_s: spec.onset_s,
            duty: spec.duty,
            on: rng.random::<f64>() < spec.duty,
        };
        self.pose = Pose2D {
            x: 0.0,
            y: 0.0,
            heading: rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
        };
        for a in &mut self.motor_angle {
            *a = rng.random_range(0.0..std::f64::consts::TAU);
        }
        self.counts = self.true_counts();
        self.lost = 0.0;
        // The episode's clock: the PWM ripple's phase, the fixes and the fault's onset.
        self.clock_s = 0.0;
        self.next_fix_s = 0.0;
        self.twist = self.limited(Twist {
            linear: spec.speed_m_s,
            angular: spec.angular_rad_s,
        });
        self.accel = (0.0, 0.0);
        self.command = self.twist;
        self.command_expires_s = f64::INFINITY;
        self.episode = Some(Episode {
            spec,
            rng,
            clock_s: 0.0,
            ticks: 0,
            driving: true,
        });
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

    /// The motor the fault hits.
    #[must_use]
    pub fn fault_motor(&self) -> usize {
        self.fault_motor
    }

    /// Remembers the emission stamp of the twist command in effect (echoed in readings, so the
    /// twin can measure command-to-mirror latency).
    pub fn set_command_stamp(&mut self, stamp_ns: u64) {
        self.command_stamp_ns = Some(stamp_ns);
    }

    /// Commands a twist, held for `timeout_s` unless a newer one arrives; a bench episode's
    /// own motion stops (its fault and stamps go on).
    pub fn command(&mut self, linear: f64, angular: f64, timeout_s: f64) {
        if let Some(e) = &mut self.episode {
            e.driving = false;
        }
        self.set_twist(linear, angular, self.clock_s + timeout_s);
    }

    fn set_twist(&mut self, linear: f64, angular: f64, expires_s: f64) {
        let wanted = Twist {
            linear: linear.clamp(-self.base.max_speed_m_s, self.base.max_speed_m_s),
            angular: angular.clamp(-self.base.max_yaw_rate_rad_s, self.base.max_yaw_rate_rad_s),
        };
        self.command = self.limited(wanted);
        self.command_expires_s = expires_s;
    }

    /// `twist` within the wheel speed limit, keeping its curvature.
    fn limited(&self, twist: Twist) -> Twist {
        let (l, r, _) = self.drive.inverse_limited(twist);
        self.drive.forward(l, r)
    }

    /// Stops the base at once (e-stop: motors short-braked); a bench episode's motion ends.
    pub fn halt(&mut self) {
        if let Some(e) = &mut self.episode {
            e.driving = false;
        }
        self.command = Twist::default();
        self.twist = Twist::default();
        self.accel = (0.0, 0.0);
    }

    /// Wheel speeds (left, right), rad/s, for a body twist.
    #[must_use]
    pub fn wheel_speeds(&self, twist: Twist) -> (f64, f64) {
        self.drive.inverse(twist)
    }

    fn true_counts(&self) -> [i64; 4] {
        self.motor_angle
            .map(|a| (a / std::f64::consts::TAU * self.params.encoder_cpr).floor() as i64)
    }

    /// Advances by `dt` and returns a reading. A bench episode draws from its own seed;
    /// otherwise `rng` is used.
    pub fn step(&mut self, dt: f64, rng: &mut impl Rng) -> DriveReading {
        let Some(mut e) = self.episode.take() else {
            let t = self.clock_s;
            return self.physics(dt, t, rng);
        };
        if e.driving {
            let s = e.spec;
            let v = s.speed_m_s
                + s.sweep_m_s * (std::f64::consts::TAU * e.clock_s / s.sweep_period_s).sin();
            self.set_twist(v, s.angular_rad_s, f64::INFINITY);
        }
        let mut r = self.physics(dt, e.clock_s, &mut e.rng);
        r.bench = Some(BenchTick {
            episode: e.spec.id,
            tick: e.ticks,
        });
        e.clock_s += dt;
        e.ticks += 1;
        self.episode = Some(e);
        r
    }

    fn physics(&mut self, dt: f64, fault_clock_s: f64, rng: &mut impl Rng) -> DriveReading {
        self.clock_s += dt;
        let target = if self.clock_s > self.command_expires_s {
            Twist::default()
        } else {
            self.command
        };
        let p = self.params;
        let env = self.env;
        let max_dv = self.base.max_acceleration_m_s2 * dt;
        let max_dw = p.max_yaw_acceleration * dt;
        let dv = (target.linear - self.twist.linear).clamp(-max_dv, max_dv);
        let dw = (target.angular - self.twist.angular).clamp(-max_dw, max_dw);
        self.accel = (dv / dt, dw / dt);
        let v_mid = self.twist.linear + dv / 2.0;
        let w_mid = self.twist.angular + dw / 2.0;
        self.twist.linear += dv;
        self.twist.angular += dw;
        let present = self.fault != DriveFault::F0 && self.presence.step(fault_clock_s, dt, rng);
        let s = if present { self.severity } else { 0.0 };
        self.move_base(v_mid, w_mid, dt, s);

        let (wl, wr) = self.wheel_speeds(self.twist);
        let wheel_speeds = [wl, wl, wr, wr];
        let mass = self.base.mass_kg + p.payload_kg + env.extra_payload_kg;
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
        // Per wheel, + on the right.
        let side_force = yaw_moment / self.base.track_m / 2.0;
        // The grade climbed along the heading on the slope, and its force per wheel.
        let grade = (self.slope_rad.tan() * self.pose.heading.cos()).atan();
        let grade_force = mass * GRAVITY * grade.sin() / 4.0;
        // Temperature: copper +0.39 %/K, magnets -0.12 %/K, grease friction -1 %/K.
        let dtemp = env.temperature_c - 25.0;
        let noise_i = Normal::new(0.0, p.current_noise_a.max(0.0)).ok();
        let noise_v = Normal::new(0.0, p.voltage_noise_v.max(0.0)).ok();
        let ripple_gain = env.supply_v / p.supply_v;
        let before = self.true_counts();
        let windup = self.windup(s, mass, grade, wheel_speeds);
        let mut motors = Vec::with_capacity(4);
        for (i, name) in self.base.motors.iter().enumerate().take(4) {
            let u = self.unit[i];
            let k_t = p.k_t * u.k_t * (1.0 - 0.0012 * dtemp);
            let winding = p.winding_ohm * u.winding * (1.0 + 0.0039 * dtemp);
            let no_load = p.no_load_a * u.no_load * (1.0 - 0.01 * dtemp).max(0.5);
            let efficiency = (p.gear_efficiency * u.efficiency).min(0.98);
            let w = wheel_speeds[i];
            let mut rolling =
                env.rolling_resistance * mass * GRAVITY * grade.cos() / 4.0 * (w / 0.5).tanh();
            if self.fault == DriveFault::F4 && i == self.fault_motor {
                rolling *= 1.0 + F4_ROLLING_GAIN * s;
            }
            let side = if i < 2 { -side_force } else { side_force };
            let force = mass * self.accel.0 / 4.0 + rolling + side + grade_force + windup[i];
            let torque_motor = force * r / (g * efficiency);
            let omega_motor = w * g;
            let mut current = torque_motor / k_t + no_load * (omega_motor / 10.0).tanh();
            if i == self.fault_motor {
                current += fault_current(self.fault, s, current, self.motor_angle[i], omega_motor);
            }
            let voltage =
                (k_t * omega_motor + current * winding).clamp(-env.supply_v, env.supply_v);
            self.motor_angle[i] += omega_motor * dt;
            let (f, phase) = env.ripple[i];
            let ripple = p.pwm_ripple_a
                * ripple_gain
                * (std::f64::consts::TAU * f * self.clock_s / dt + phase).sin();
            let current_read = (current + ripple + noise_i.map_or(0.0, |n| n.sample(rng)))
                * env.current_gain[i]
                + env.current_offset_a[i];
            let voltage_read =
                voltage + env.voltage_offset_v[i] + noise_v.map_or(0.0, |n| n.sample(rng));
            motors.push(MotorState {
                name: name.clone(),
                current_a: quantise(current_read, p.current_lsb_a, 10.0),
                voltage_v: quantise(voltage_read, p.voltage_lsb_v, 50.0),
                wheel_speed_rad_s: 0.0,
                encoder_count: 0,
            });
        }
        self.read_encoders(&before, &mut motors, s, dt);
        DriveReading {
            motors,
            pose: self.pose,
            twist: self.twist,
            wheel_speeds,
            command_stamp_ns: self.command_stamp_ns,
            fix: self.fix(rng),
            bench: None,
        }
    }

    /// Encoders: each counts its motor's edges since `before`; F5 (at present severity `s`)
    /// loses a share of one encoder's edges. The speed read is the count's change over `dt`.
    fn read_encoders(&mut self, before: &[i64; 4], motors: &mut [MotorState], s: f64, dt: f64) {
        let p = self.params;
        let after = self.true_counts();
        let to_wheel = std::f64::consts::TAU / (p.encoder_cpr * self.base.gear_ratio * dt);
        for (i, m) in motors.iter_mut().enumerate() {
            let mut delta = after[i] - before[i];
            if self.fault == DriveFault::F5 && i == self.fault_motor && s > 0.0 {
                let share = 0.2 + 0.8 * s;
                self.lost += delta as f64 * share;
                let whole = self.lost.trunc();
                self.lost -= whole;
                delta -= whole as i64;
            }
            self.counts[i] += delta;
            m.encoder_count = self.counts[i];
            m.wheel_speed_rad_s = delta as f64 * to_wheel;
        }
    }
}

impl DriveEmulator {
    /// Moves the base by the twist the wheels roll at, with the tyres' slip (and F4's soft
    /// tyre, at present severity `s`) over `dt`.
    fn move_base(&mut self, v_mid: f64, w_mid: f64, dt: f64, s: f64) {
        // The wheels roll at the kinematic speeds of the twist (seed 001 eq. 6); the base moves
        // with the tyres' slip: a little less forward, and less yaw the harder it turns.
        let yaw_slip = (self.params.slip_yaw_per_m_s2 * (v_mid * w_mid).abs()).min(0.5);
        // F4: the soft tyre rolls on a smaller radius, so its side (two wheels) covers less
        // ground than its wheel speed says and the base yaws towards it.
        let (v_eff, w_eff) = if self.fault == DriveFault::F4 && s > 0.0 {
            let eps = F4_RADIUS_LOSS * s / 2.0;
            let half = self.base.track_m / 2.0;
            let (mut vl, mut vr) = (v_mid - w_mid * half, v_mid + w_mid * half);
            if self.fault_motor < 2 {
                vl *= 1.0 - eps;
            } else {
                vr *= 1.0 - eps;
            }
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
}

pub use kinematics::diff_drive::wrap_angle;
