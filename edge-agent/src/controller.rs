//! The emulated robot controller (and its PLC logic): modes, e-stop, trajectory execution,
//! idempotent dispatch, events. One [`Controller`] per robot; no I/O.

use std::collections::{HashSet, VecDeque};

use protocol::messages::command::{
    EStop, FaultCommand, GripperCommand, JointTrajectory, ModeCommand, TwistCommand,
};
use protocol::messages::telemetry::{
    ControllerMode, Pose2D, Severity, TrajectoryPhase, TrajectoryProgress,
};
use protocol::robots::RobotDescription;
use protocol::RobotKind;
use protocol::{Command, CommandError, EventCode};
use rand::rngs::StdRng;
use rand::SeedableRng;

use crate::emulator::drive::DriveReading;
use crate::emulator::gripper::GripperReading;
use crate::emulator::servo::JointMeasurement;
use kinematics::trajectory::TimedTrajectory;

use crate::emulator::{
    ArmServo, DriveEmulator, DriveParams, GripperEmulator, GripperParams, ServoParams,
};

/// How many trajectory ids a controller remembers to refuse duplicates.
pub const REMEMBERED_IDS: usize = 4096;

/// Position error below which a finished trajectory counts as reached (rad or m).
pub const GOAL_TOLERANCE: f64 = 1.0e-3;

/// Time after a trajectory's end within which it must settle, s.
pub const SETTLE_TIMEOUT_S: f64 = 5.0;

/// A stalled joint this far behind its reference (rad, or m) aborts the motion.
pub const STALL_ABORT_ERROR: f64 = 0.05;

/// A command as the controller receives it: decoded by the catalogue, or why it could not be
/// (reported as a `command.rejected` event).
pub type Incoming = Result<Command, CommandError>;

/// An event to publish.
#[derive(Debug, Clone, PartialEq)]
pub struct PendingEvent {
    /// Severity.
    pub severity: Severity,
    /// Code.
    pub code: EventCode,
    /// Text.
    pub message: String,
    /// Tick.
    pub tick: u64,
    /// Subject id.
    pub subject: Option<String>,
}

/// Everything the emulator measured on one tick.
#[derive(Debug, Clone)]
pub struct TickOutput {
    /// Joints.
    pub joints: JointMeasurement,
    /// Gripper, for robots with one.
    pub gripper: Option<GripperReading>,
    /// Drive, for mobile robots.
    pub drive: Option<DriveReading>,
}

/// Physical imperfections and parameters of one emulated robot.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EmulatorParams {
    /// Servos.
    pub servo: ServoParams,
    /// Gripper.
    pub gripper: GripperParams,
    /// Drive.
    pub drive: DriveParams,
}

/// One emulated robot controller.
#[derive(Debug)]
pub struct Controller {
    robot: String,
    description: &'static RobotDescription,
    mode: ControllerMode,
    estop: bool,
    estop_reason: Option<String>,
    servo: ArmServo,
    hold: Vec<f64>,
    gripper: Option<GripperEmulator>,
    drive: Option<DriveEmulator>,
    active: Option<TimedTrajectory>,
    last: Option<TrajectoryProgress>,
    seen_ids: HashSet<String>,
    seen_order: VecDeque<String>,
    tick: u64,
    rng: StdRng,
    faults: Vec<String>,
    events: Vec<PendingEvent>,
    status_changed: bool,
}

impl Controller {
    /// A controller at its robot's home position, in auto mode, e-stop released.
    #[must_use]
    pub fn new(robot: &str, kind: RobotKind, params: EmulatorParams, seed: u64) -> Self {
        let description = kind.description();
        let home = description.home();
        let mut rng = StdRng::seed_from_u64(seed);
        let drive = description.mobile_base.clone().map(|b| {
            let mut d = DriveEmulator::new(
                b,
                params.drive,
                Pose2D {
                    x: 1.0,
                    y: 1.0,
                    heading: 0.0,
                },
            );
            // This robot's own tolerances, from its seed.
            d.vary_unit(&mut rng);
            d
        });
        Self {
            robot: robot.to_owned(),
            description,
            mode: ControllerMode::Auto,
            estop: false,
            estop_reason: None,
            servo: ArmServo::new(&description.joints, &home, params.servo),
            hold: home,
            gripper: description
                .gripper
                .clone()
                .map(|g| GripperEmulator::new(g, params.gripper)),
            drive,
            active: None,
            last: None,
            seen_ids: HashSet::new(),
            seen_order: VecDeque::new(),
            tick: 0,
            rng,
            faults: Vec::new(),
            events: Vec::new(),
            status_changed: true,
        }
    }

    /// Robot id.
    #[must_use]
    pub fn robot(&self) -> &str {
        &self.robot
    }

    /// Robot description.
    #[must_use]
    pub fn description(&self) -> &'static RobotDescription {
        self.description
    }

    /// Control ticks completed.
    #[must_use]
    pub fn tick(&self) -> u64 {
        self.tick
    }

    /// Mode.
    #[must_use]
    pub fn mode(&self) -> ControllerMode {
        self.mode
    }

    /// E-stop engaged, and why.
    #[must_use]
    pub fn estop(&self) -> (bool, Option<&str>) {
        (self.estop, self.estop_reason.as_deref())
    }

    /// Current or last trajectory.
    #[must_use]
    pub fn trajectory(&self) -> Option<TrajectoryProgress> {
        match &self.active {
            Some(a) => Some(TrajectoryProgress {
                id: a.id.clone(),
                phase: TrajectoryPhase::Executing,
                progress: a.progress(),
                abort_reason: None,
            }),
            None => self.last.clone(),
        }
    }

    /// Active faults.
    #[must_use]
    pub fn faults(&self) -> &[String] {
        &self.faults
    }

    /// True positions of the joints.
    #[must_use]
    pub fn positions(&self) -> Vec<f64> {
        self.servo.positions()
    }

    /// Takes the events raised since the last call.
    pub fn take_events(&mut self) -> Vec<PendingEvent> {
        std::mem::take(&mut self.events)
    }

    /// True once after anything in the status changed (mode, e-stop, trajectory phase).
    pub fn take_status_changed(&mut self) -> bool {
        std::mem::replace(&mut self.status_changed, false)
    }

    fn event(
        &mut self,
        severity: Severity,
        code: EventCode,
        message: String,
        subject: Option<String>,
    ) {
        self.events.push(PendingEvent {
            severity,
            code,
            message,
            tick: self.tick,
            subject,
        });
    }

    fn reject(&mut self, what: &str, reason: &str, subject: Option<String>) {
        self.event(
            Severity::Warning,
            EventCode::CommandRejected,
            format!("{what} rejected: {reason}"),
            subject,
        );
    }

    fn finish(&mut self, phase: TrajectoryPhase, reason: Option<String>) {
        if let Some(a) = self.active.take() {
            let code = match phase {
                TrajectoryPhase::Completed => EventCode::TrajectoryCompleted,
                _ => EventCode::TrajectoryAborted,
            };
            let message = match &reason {
                Some(r) => format!("trajectory {} aborted: {r}", a.id),
                None => format!("trajectory {} completed in {:.3} s", a.id, a.elapsed_s),
            };
            let severity = if phase == TrajectoryPhase::Completed {
                Severity::Info
            } else {
                Severity::Warning
            };
            self.event(severity, code, message, Some(a.id.clone()));
            let progress = if phase == TrajectoryPhase::Completed {
                1.0
            } else {
                a.progress()
            };
            self.last = Some(TrajectoryProgress {
                id: a.id,
                phase,
                progress,
                abort_reason: reason,
            });
            self.hold = self.servo.positions();
            self.status_changed = true;
        }
    }

    /// Applies a command; everything it refuses becomes an event.
    pub fn handle(&mut self, cmd: Incoming) {
        match cmd {
            Ok(Command::Estop(e)) => self.handle_estop(&e),
            Ok(Command::Trajectory(t)) => self.handle_trajectory(&t),
            Ok(Command::Twist(t)) => self.handle_twist(&t),
            Ok(Command::Gripper(g)) => self.handle_gripper(&g),
            Ok(Command::Mode(m)) => self.handle_mode(&m),
            Ok(Command::Fault(f)) => self.handle_fault(&f),
            Err(e) => self.event(
                Severity::Warning,
                EventCode::CommandRejected,
                e.rejection(),
                None,
            ),
        }
    }

    fn handle_estop(&mut self, e: &EStop) {
        if e.engage {
            let was = self.estop;
            self.estop = true;
            self.estop_reason = Some(format!("{} (from {})", e.reason, e.header.issuer));
            self.servo.halt();
            if let Some(d) = &mut self.drive {
                d.halt();
            }
            if let Some(g) = &mut self.gripper {
                g.halt();
            }
            self.finish(
                TrajectoryPhase::Aborted,
                Some(format!("e-stop by {}: {}", e.header.issuer, e.reason)),
            );
            if !was {
                self.event(
                    Severity::Alarm,
                    EventCode::EstopEngaged,
                    format!("e-stop engaged by {}: {}", e.header.issuer, e.reason),
                    None,
                );
            }
        } else if self.estop {
            self.estop = false;
            self.estop_reason = None;
            self.hold = self.servo.positions();
            self.event(
                Severity::Info,
                EventCode::EstopReleased,
                format!("e-stop released by {}", e.header.issuer),
                None,
            );
        }
        self.status_changed = true;
    }

    fn remember(&mut self, id: &str) -> bool {
        if self.seen_ids.contains(id) {
            return false;
        }
        self.seen_ids.insert(id.to_owned());
        self.seen_order.push_back(id.to_owned());
        if self.seen_order.len() > REMEMBERED_IDS {
            if let Some(old) = self.seen_order.pop_front() {
                self.seen_ids.remove(&old);
            }
        }
        true
    }

    fn handle_trajectory(&mut self, t: &JointTrajectory) {
        let subject = Some(t.id.clone());
        if self.seen_ids.contains(&t.id) {
            self.event(
                Severity::Info,
                EventCode::TrajectoryDuplicate,
                format!(
                    "trajectory {} was already received; not executed again",
                    t.id
                ),
                subject,
            );
            return;
        }
        if self.estop {
            self.remember(&t.id);
            return self.reject(
                &format!("trajectory {}", t.id),
                "e-stop is engaged",
                subject,
            );
        }
        if self.mode != ControllerMode::Auto {
            self.remember(&t.id);
            return self.reject(
                &format!("trajectory {}", t.id),
                &format!("controller is in {} mode; switch to auto first", self.mode),
                subject,
            );
        }
        if self.description.is_mobile() {
            self.remember(&t.id);
            return self.reject(
                &format!("trajectory {}", t.id),
                &format!(
                    "a {} is driven by twist commands, not joint trajectories",
                    self.description.kind
                ),
                subject,
            );
        }
        match TimedTrajectory::accept(t, self.description, &self.servo.positions()) {
            Ok(active) => {
                self.remember(&t.id);
                if self.active.is_some() {
                    self.finish(
                        TrajectoryPhase::Aborted,
                        Some(format!("superseded by {}", t.id)),
                    );
                }
                self.event(
                    Severity::Info,
                    EventCode::TrajectoryAccepted,
                    format!(
                        "trajectory {} accepted: {} points, {:.3} s",
                        t.id,
                        t.points.len(),
                        active.duration_s()
                    ),
                    subject,
                );
                self.active = Some(active);
                self.status_changed = true;
            }
            Err(e) => {
                self.remember(&t.id);
                self.reject(&format!("trajectory {}", t.id), &e.to_string(), subject);
            }
        }
    }

    fn handle_twist(&mut self, t: &TwistCommand) {
        if self.estop {
            return self.reject("twist", "e-stop is engaged", None);
        }
        match &mut self.drive {
            Some(d) => {
                d.command(t.linear, t.angular, t.timeout_s);
                d.set_command_stamp(t.header.stamp_ns);
            }
            None => self.reject(
                "twist",
                &format!("a {} has no mobile base", self.description.kind),
                None,
            ),
        }
    }

    /// A fault of one arm joint: a stall (the joint holds under full torque; a motion that
    /// needs it is aborted) or an encoder loss (its reading freezes), or its clearing.
    fn handle_joint_fault(
        &mut self,
        f: &FaultCommand,
        jf: &protocol::messages::command::JointFault,
    ) {
        use protocol::messages::command::JointFaultKind;
        if self.drive.is_some() {
            return self.reject(
                "fault",
                &format!(
                    "a {} has no arm joints: drive faults are F0-F5",
                    self.description.kind
                ),
                None,
            );
        }
        let Some(i) = self
            .description
            .joints
            .iter()
            .position(|j| j.name == jf.joint)
        else {
            return self.reject(
                "fault",
                &format!(
                    "no joint `{}` on a {} (its joints: {})",
                    jf.joint,
                    self.description.kind,
                    self.description.joint_names().join(", ")
                ),
                None,
            );
        };
        self.servo.set_fault(i, jf.kind);
        let tag = |k: JointFaultKind| format!("joint.{}:{}", k.as_str(), jf.joint);
        for k in [JointFaultKind::Stall, JointFaultKind::EncoderLoss] {
            if jf.kind == JointFaultKind::Clear || k == jf.kind {
                let t = tag(k);
                self.faults.retain(|x| *x != t);
            }
        }
        if jf.kind != JointFaultKind::Clear {
            self.faults.push(tag(jf.kind));
        }
        self.status_changed = true;
        self.event(
            Severity::Info,
            EventCode::FaultInjected,
            format!(
                "joint fault {} on `{}` by {}",
                jf.kind.as_str(),
                jf.joint,
                f.header.issuer
            ),
            None,
        );
    }

    fn handle_fault(&mut self, f: &FaultCommand) {
        if let Some(jf) = &f.joint {
            return self.handle_joint_fault(f, jf);
        }
        let Some(d) = &mut self.drive else {
            return self.reject(
                "fault",
                &format!(
                    "a {} has no drive to inject {:?} into",
                    self.description.kind, f.fault
                ),
                None,
            );
        };
        if let Some(c) = f.condition {
            d.set_condition(c.payload_kg, c.slope_deg);
        }
        match f.episode {
            Some(e) => d.start_episode(f.fault, f.severity, e),
            None => d.set_fault(f.fault, f.severity),
        }
        let motor = d.fault_motor();
        let condition = f.condition.map(|c| {
            format!(
                ", payload {:.1} kg, slope {:.1} degrees",
                c.payload_kg, c.slope_deg
            )
        });
        let episode = f.episode.map(|e| {
            format!(
                ", bench episode {} (onset {:.2} s, duty {:.2}, {:.2} m/s +- {:.2}, {:.2} rad/s)",
                e.id, e.onset_s, e.duty, e.speed_m_s, e.sweep_m_s, e.angular_rad_s
            )
        });
        let code = format!("{:?}", f.fault);
        self.faults.retain(|x| !x.starts_with('F'));
        if f.fault != protocol::messages::command::DriveFault::F0 {
            self.faults.push(code.clone());
        }
        self.status_changed = true;
        self.event(
            Severity::Info,
            EventCode::FaultInjected,
            format!(
                "drive fault {code} injected at severity {:.2} on motor {motor}{}{} by {}",
                f.severity,
                condition.unwrap_or_default(),
                episode.unwrap_or_default(),
                f.header.issuer
            ),
            None,
        );
    }

    fn handle_gripper(&mut self, g: &GripperCommand) {
        if self.estop {
            return self.reject("gripper", "e-stop is engaged", None);
        }
        match &mut self.gripper {
            Some(gr) => gr.command(g.opening_pct, g.cable_diameter_mm),
            None => self.reject(
                "gripper",
                &format!("a {} has no gripper", self.description.kind),
                None,
            ),
        }
    }

    fn handle_mode(&mut self, m: &ModeCommand) {
        if m.mode == self.mode {
            return;
        }
        if self.active.is_some() {
            self.finish(
                TrajectoryPhase::Aborted,
                Some(format!("mode switched to {}", m.mode)),
            );
        }
        self.mode = m.mode;
        self.event(
            Severity::Info,
            EventCode::ModeChanged,
            format!("mode switched to {} by {}", m.mode, m.header.issuer),
            None,
        );
        self.status_changed = true;
    }

    /// Advances the robot by one control period `dt` and measures it.
    pub fn step(&mut self, dt: f64) -> TickOutput {
        self.tick += 1;
        let n = self.servo.len();
        let drive = if let Some(d) = &mut self.drive {
            let reading = d.step(dt, &mut self.rng);
            if self.estop {
                self.servo.halt();
            } else {
                self.servo.set_velocities(&reading.wheel_speeds, dt);
            }
            Some(reading)
        } else {
            None
        };
        if drive.is_none() && !self.estop {
            let (reference, velocity) = match &mut self.active {
                Some(a) => {
                    a.elapsed_s += dt;
                    a.sample(self.servo.reference_time(a.elapsed_s))
                }
                None => (self.hold.clone(), vec![0.0; n]),
            };
            self.servo.step(&reference, &velocity, dt);
            // A stalled joint that the motion needs to move aborts it.
            let stuck = self.servo.stalled().into_iter().find_map(|i| {
                let err = (reference[i] - self.servo.positions()[i]).abs();
                (err > STALL_ABORT_ERROR).then_some((i, err))
            });
            if let (Some((i, err)), true) = (stuck, self.active.is_some()) {
                let name = self.description.joints[i].name.clone();
                self.finish(
                    TrajectoryPhase::Aborted,
                    Some(format!(
                        "joint `{name}` stalled: {err:.3} behind its reference"
                    )),
                );
            }
            if let Some(a) = &self.active {
                if a.elapsed_s >= a.duration_s() {
                    let err = a
                        .goal()
                        .iter()
                        .zip(self.servo.positions())
                        .map(|(g, q)| (g - q).abs())
                        .fold(0.0, f64::max);
                    if err < GOAL_TOLERANCE {
                        self.finish(TrajectoryPhase::Completed, None);
                    } else if a.elapsed_s > a.duration_s() + SETTLE_TIMEOUT_S {
                        self.finish(
                            TrajectoryPhase::Aborted,
                            Some(format!(
                                "did not settle: error {err:.4} after {SETTLE_TIMEOUT_S} s"
                            )),
                        );
                    }
                }
            }
        }
        let gripper = if let Some(g) = &mut self.gripper {
            let r = g.step(dt, &mut self.rng);
            let damage = self
                .description
                .gripper
                .as_ref()
                .map_or(f64::INFINITY, |s| s.damage_current_ma);
            let over = r.current_ma > damage;
            let code = EventCode::GripperOvercurrent;
            let has = self.faults.iter().any(|f| code == f.as_str());
            if over && !has {
                self.faults.push(code.to_string());
                self.event(
                    Severity::Alarm,
                    EventCode::GripperOvercurrent,
                    format!(
                        "gripper current {:.1} mA above the damage level {damage:.0} mA",
                        r.current_ma
                    ),
                    None,
                );
                self.status_changed = true;
            } else if !over && has {
                self.faults.retain(|f| code != f.as_str());
                self.status_changed = true;
            }
            Some(r)
        } else {
            None
        };
        let joints = self.servo.measure(&mut self.rng);
        TickOutput {
            joints,
            gripper,
            drive,
        }
    }
}

#[cfg(test)]
#[path = "controller_tests.rs"]
mod tests;
