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

/// One motor of this robot unit: its constants relative to the nominal ones.
#[derive(Debug, Clone, Copy, PartialEq)]
struct MotorUnit {
    k_t: f64,
    winding: f64,
    no_load: f64,
    efficiency: f64,
}

impl MotorUnit {
    const NOMINAL: Self = Self {
        k_t: 1.0,
        winding: 1.0,
        no_load: 1.0,
        efficiency: 1.0,
    };
}

/// What a bench episode (or, outside the bench, the robot's start) draws: the floor, the
/// motors' temperature, the battery, an extra payload and the sensors' offsets and gains.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Environment {
    rolling_resistance: f64,
    temperature_c: f64,
    supply_v: f64,
    extra_payload_kg: f64,
    current_offset_a: [f64; 4],
    current_gain: [f64; 4],
    voltage_offset_v: [f64; 4],
    /// Aliased PWM ripple: frequency (fraction of the sampling rate) and phase per motor.
    ripple: [(f64, f64); 4],
}

impl Environment {
    fn nominal(p: &DriveParams) -> Self {
        Self {
            rolling_resistance: p.rolling_resistance,
            temperature_c: 25.0,
            supply_v: p.supply_v,
            extra_payload_kg: 0.0,
            current_offset_a: [0.0; 4],
            current_gain: [1.0; 4],
            voltage_offset_v: [0.0; 4],
            ripple: [(0.23, 0.0), (0.31, 1.0), (0.37, 2.0), (0.41, 3.0)],
        }
    }

    fn draw(p: &DriveParams, rng: &mut impl Rng) -> Self {
        let mut e = Self::nominal(p);
        if !p.variation {
            return e;
        }
        let normal = |rng: &mut dyn rand::RngCore, sd: f64| {
            Normal::new(0.0, sd).map_or(0.0, |n| n.sample(rng))
        };
        e.rolling_resistance = rng.random_range(0.015..0.05);
        e.temperature_c = rng.random_range(5.0..45.0);
        e.supply_v = rng.random_range(21.5..26.5);
        e.extra_payload_kg = rng.random_range(0.0..3.0);
        for m in 0..4 {
            e.current_offset_a[m] = normal(rng, 0.03);
            e.current_gain[m] = 1.0 + normal(rng, 0.02);
            e.voltage_offset_v[m] = normal(rng, 0.08);
            e.ripple[m] = (
                rng.random_range(0.05..0.5),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
        }
        e
    }
}

/// The fault's presence over time: its onset and, for the intermittent ones, bursts.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Presence {
    onset_s: f64,
    duty: f64,
    on: bool,
}

impl Presence {
    /// Mean length of a burst, s.
    const BURST_S: f64 = 0.25;

    fn always() -> Self {
        Self {
            onset_s: 0.0,
            duty: 1.0,
            on: true,
        }
    }

    /// Advances by `dt` at episode time `t`; whether the fault is present now.
    fn step(&mut self, t: f64, dt: f64, rng: &mut impl Rng) -> bool {
        if t < self.onset_s {
            return false;
        }
        if self.duty >= 1.0 {
            return true;
        }
        // A two-state Markov chain whose stationary share of "on" is the duty.
        let off_rate = dt / Self::BURST_S;
        let on_rate = off_rate * self.duty / (1.0 - self.duty);
        let flip = if self.on { off_rate } else { on_rate };
        if rng.random::<f64>() < flip.min(1.0) {
            self.on = !self.on;
        }
        self.on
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

/// The motor a fault hits outside the bench (seed 001 Table 1's description).
#[must_use]
pub fn table1_motor(fault: DriveFault) -> usize {
    match fault {
        DriveFault::F0 | DriveFault::F1 | DriveFault::F4 => 0,
        DriveFault::F2 => 2,
        DriveFault::F3 => 3,
        DriveFault::F5 => 1,
    }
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

    /// F4's wind-up, per wheel, N: the soft tyre rolls on a smaller radius than its sidemate at
    /// the same wheel speed, so the chassis drags it (its longitudinal slip, shared by the two
    /// tyres of that side, times the tyres' slip stiffness `7 x` their normal load): the soft
    /// wheel's motor brakes, its sidemate's pushes harder.
    fn windup(&self, s: f64, mass: f64, grade: f64, wheel_speeds: [f64; 4]) -> [f64; 4] {
        let mut w = [0.0; 4];
        if self.fault != DriveFault::F4 || s <= 0.0 {
            return w;
        }
        let slip = F4_RADIUS_LOSS * s / 2.0;
        let stiffness = F4_SLIP_STIFFNESS * mass * GRAVITY * grade.cos() / 4.0;
        let soft = self.fault_motor;
        let mate = soft ^ 1;
        let force = stiffness * slip * (wheel_speeds[soft] / 0.5).tanh();
        w[soft] = -force;
        w[mate] = force;
        w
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

/// A reading through a converter of step `lsb` saturating at `+-full`.
fn quantise(x: f64, lsb: f64, full: f64) -> f64 {
    if lsb <= 0.0 {
        return x.clamp(-full, full);
    }
    ((x.clamp(-full, full) / lsb).round() * lsb).clamp(-full, full)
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

/// The extra current of the faulty motor at present severity `s`, A (see the module doc).
fn fault_current(fault: DriveFault, s: f64, current: f64, angle: f64, omega_motor: f64) -> f64 {
    if s <= 0.0 {
        return 0.0;
    }
    match fault {
        // F1, bearing: friction and the outer-race defect frequency
        // BPFO = n/2 (1 - d/D) f_r = 3.0 f_r (8 balls, d/D = 0.25) in the current.
        DriveFault::F1 => {
            s * (F1_FRICTION_A * omega_motor.signum() + F1_RIPPLE_A * (BPFO_ORDER * angle).sin())
        }
        // F2, reducer: the broken tooth of the 20-tooth pinion hits once per pinion
        // revolution (sidebands f_mesh +- f_r around the gear-mesh frequency).
        DriveFault::F2 => {
            let phase = (angle / std::f64::consts::TAU).rem_euclid(1.0);
            s * F2_IMPULSE_A * (-((phase - 0.5) / 0.04).powi(2) / 2.0).exp() * omega_motor.signum()
        }
        // F3, driver with one phase open: two phases carry the torque (the current rises by
        // half) with a ripple at twice the electrical frequency (4 pole pairs: 8 f_r).
        DriveFault::F3 => {
            s * current.abs().max(0.2)
                * (0.5 + 0.4 * (2.0 * POLE_PAIRS * angle).sin().abs())
                * current.signum()
        }
        DriveFault::F0 | DriveFault::F4 | DriveFault::F5 => 0.0,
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
/// F4: the soft tyre's extra rolling resistance at full severity (fraction).
const F4_ROLLING_GAIN: f64 = 0.8;
/// F4: the tyres' longitudinal slip stiffness per newton of normal load (per unit slip).
const F4_SLIP_STIFFNESS: f64 = 7.0;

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
        // Wind-up: the soft front-left tyre's motor brakes, its sidemate pushes harder.
        assert!(
            rms_current(&f4, 1) > rms_current(&normal, 1) + 0.2,
            "{} vs {}",
            rms_current(&f4, 1),
            rms_current(&normal, 1)
        );
        let mean = |r: &[DriveReading], m: usize| {
            r[500..].iter().map(|x| x.motors[m].current_a).sum::<f64>() / 500.0
        };
        assert!(mean(&f4, 0) < mean(&normal, 0) - 0.2);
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

    fn episode(id: u64, motor: u8, onset_s: f64, duty: f64) -> BenchEpisode {
        BenchEpisode {
            id,
            seed: 40 + id,
            motor,
            onset_s,
            duty,
            speed_m_s: 0.6,
            sweep_m_s: 0.2,
            sweep_period_s: 3.0,
            angular_rad_s: 0.0,
        }
    }

    fn bench_run(
        fault: DriveFault,
        severity: f64,
        e: BenchEpisode,
        ticks: usize,
    ) -> Vec<DriveReading> {
        let mut d = drive();
        let mut unit = rand::rngs::StdRng::seed_from_u64(9);
        d.vary_unit(&mut unit);
        // Whatever ran before, and whatever the caller's rng: the episode restarts the physics.
        let mut rng = rand::rngs::StdRng::seed_from_u64(e.id * 7 + 1);
        d.command(0.3, 0.5, 10.0);
        for _ in 0..e.id * 13 {
            d.step(0.02, &mut rng);
        }
        d.start_episode(fault, severity, e);
        (0..ticks).map(|_| d.step(0.02, &mut rng)).collect()
    }

    #[test]
    fn an_episode_gives_the_same_samples_whatever_ran_before() {
        let e = episode(3, 2, 0.4, 0.6);
        let a = bench_run(DriveFault::F3, 0.7, e, 200);
        // The same episode after another history (bench_run's history depends on the id).
        let mut d = drive();
        let mut unit = rand::rngs::StdRng::seed_from_u64(9);
        d.vary_unit(&mut unit);
        let mut rng = rand::rngs::StdRng::seed_from_u64(1234);
        for _ in 0..77 {
            d.step(0.02, &mut rng);
        }
        d.start_episode(DriveFault::F3, 0.7, e);
        let b: Vec<DriveReading> = (0..200).map(|_| d.step(0.02, &mut rng)).collect();
        let first = a.iter().zip(&b).position(|(x, y)| x != y);
        assert!(first.is_none(), "the runs differ from tick {first:?}");
        assert_eq!(
            a[0].bench,
            Some(BenchTick {
                episode: 3,
                tick: 0
            })
        );
        assert_eq!(a[199].bench.map(|t| t.tick), Some(199));
        // Another seed, other samples.
        let c = bench_run(DriveFault::F3, 0.7, BenchEpisode { seed: 1, ..e }, 200);
        assert_ne!(a[50].motors, c[50].motors);
    }

    #[test]
    fn a_fault_hits_the_episodes_motor_from_its_onset() {
        let mean = |r: &[DriveReading], m: usize, from: usize, to: usize| {
            r[from..to]
                .iter()
                .map(|x| x.motors[m].current_a)
                .sum::<f64>()
                / (to - from) as f64
        };
        for motor in 0..4u8 {
            let e = episode(1, motor, 2.0, 1.0);
            let healthy = bench_run(DriveFault::F0, 0.0, e, 250);
            let faulty = bench_run(DriveFault::F3, 1.0, e, 250);
            for m in 0..4 {
                let before = mean(&faulty, m, 20, 95) - mean(&healthy, m, 20, 95);
                let after = mean(&faulty, m, 110, 250) - mean(&healthy, m, 110, 250);
                assert!(before.abs() < 1e-9, "motor {m} before the onset: {before}");
                if m == usize::from(motor) {
                    assert!(after > 0.1, "motor {m}: {after}");
                } else {
                    assert!(
                        after.abs() < 1e-9,
                        "motor {m} is not the faulty one: {after}"
                    );
                }
            }
        }
    }

    #[test]
    fn readings_are_quantised_and_the_speed_comes_from_counts() {
        let r = bench_run(DriveFault::F0, 0.0, episode(2, 0, 0.0, 1.0), 100);
        let p = DriveParams::default();
        let base = RobotKind::Jackal.description().mobile_base.clone().unwrap();
        for x in &r[1..] {
            for m in &x.motors {
                let steps = m.current_a / p.current_lsb_a;
                assert!((steps - steps.round()).abs() < 1e-6, "{}", m.current_a);
                let steps = m.voltage_v / p.voltage_lsb_v;
                assert!((steps - steps.round()).abs() < 1e-6, "{}", m.voltage_v);
                let counts = m.wheel_speed_rad_s * p.encoder_cpr * base.gear_ratio * 0.02
                    / std::f64::consts::TAU;
                assert!((counts - counts.round()).abs() < 1e-6, "{counts}");
            }
        }
        // F5 at full severity, always present: that encoder reads nothing, the others do.
        let r = bench_run(DriveFault::F5, 1.0, episode(2, 3, 0.0, 1.0), 100);
        assert!(r[10..].iter().all(|x| x.motors[3].wheel_speed_rad_s == 0.0));
        assert!(r[10..].iter().all(|x| x.motors[2].wheel_speed_rad_s > 1.0));
        // Incipient: a fifth of its edges lost, so it reads about 80 %.
        let r = bench_run(DriveFault::F5, 0.0001, episode(2, 3, 0.0, 1.0), 100);
        let ratio: f64 = r[10..]
            .iter()
            .map(|x| x.motors[3].wheel_speed_rad_s / x.motors[2].wheel_speed_rad_s)
            .sum::<f64>()
            / 90.0;
        assert!((ratio - 0.8).abs() < 0.02, "{ratio}");
    }

    #[test]
    fn wraps_angles() {
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-12);
    }
}
