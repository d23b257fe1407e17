//! Checking and applying one telemetry sample.

use protocol::keys::{self, ParsedKey};
use protocol::messages::telemetry::{Header, Stream};
use protocol::messages::twin::{
    MirroredGripper, MirroredJoints, MirroredStatus, SensorFault, SeqRange, StreamCounters,
    TwinState,
};
use protocol::{PerStream, Telemetry};

use super::{Entry, Mirror, Rejection};

/// The checks that need no mirror state: key layout, stream, codec, the header's robot, the
/// joint names of the robot's kind.
pub(super) fn check<'k>(key: &'k str, bytes: &[u8]) -> Result<(&'k str, Telemetry), Rejection> {
    let Some(ParsedKey::Telemetry { robot, stream }) = keys::parse(key) else {
        return Err(Rejection::BadKey(key.to_owned()));
    };
    let stream = stream.map_err(|chunk| Rejection::UnknownStream(chunk.to_owned()))?;
    let doc = Telemetry::decode(stream, bytes)?;
    let header = doc.header();
    if header.robot != robot {
        return Err(Rejection::RobotMismatch {
            key: robot.to_owned(),
            header: header.robot.clone(),
        });
    }
    if let Telemetry::Joints(j) = &doc {
        let description = header.kind.description();
        if j.names.len() != description.joints.len()
            || j.names
                .iter()
                .zip(&description.joints)
                .any(|(a, b)| *a != b.name)
        {
            return Err(Rejection::JointMismatch {
                robot: robot.to_owned(),
                kind: header.kind.to_string(),
                expected: description.joint_names(),
                found: j.names.clone(),
            });
        }
    }
    Ok((robot, doc))
}

/// A source as the rejections name it.
fn source_name(source: super::Source) -> String {
    source.map_or_else(|| "(unstamped)".to_owned(), |id| format!("{id:x}"))
}

/// Whether a sample of `robot` from `source` may be taken (creating no entry): the entry's
/// bound source, or for a robot not mirrored yet the admission of a new robot.
fn admit_new(mirror: &Mirror, inner: &super::Inner, robot: &str) -> Result<(), Rejection> {
    let a = &mirror.admission;
    if a.robots.as_ref().is_some_and(|ids| !ids.contains(robot)) {
        return Err(Rejection::NotConfigured(robot.to_owned()));
    }
    if a.require_announcement && !inner.online.contains(robot) {
        return Err(Rejection::Unannounced(robot.to_owned()));
    }
    if inner.robots.len() >= a.max_robots {
        return Err(Rejection::RobotLimit {
            robot: robot.to_owned(),
            max: a.max_robots,
        });
    }
    Ok(())
}

/// The robot's bound source, when `source` is another one that may not take its place
/// (`enforce`: the admission requires announcements). A new source takes the binding after
/// the bound one went quiet and the robot announced itself again (`now_ns`: `None` for a late
/// sample, which never moves the binding).
fn foreign(
    entry: &Entry,
    robot: &str,
    source: super::Source,
    now_ns: Option<u64>,
    enforce: bool,
) -> Result<(), Rejection> {
    let Some((bound, last)) = entry.source else {
        return Ok(());
    };
    if bound == source || !enforce {
        return Ok(());
    }
    let rebinds = now_ns.is_some_and(|now| {
        now.saturating_sub(last) >= super::admission::REBIND_QUIET_NS && entry.announced_ns > last
    });
    if !rebinds {
        return Err(Rejection::ForeignSource {
            robot: robot.to_owned(),
            bound: source_name(bound),
            found: source_name(source),
        });
    }
    tracing::info!(
        robot,
        from = source_name(bound),
        to = source_name(source),
        "the robot's telemetry now comes from another session (its agent restarted)"
    );
    Ok(())
}

/// The source check of a mirrored robot ([`foreign`]); binds the robot to `source`.
fn admit_source(
    entry: &mut Entry,
    robot: &str,
    source: super::Source,
    now_ns: u64,
    enforce: bool,
) -> Result<(), Rejection> {
    foreign(entry, robot, source, Some(now_ns), enforce)?;
    entry.source = Some((source, now_ns));
    Ok(())
}

/// The admission of a late (recovered) sample: a mirrored robot's bound source, or an
/// admissible new robot.
pub(super) fn admit_late(
    mirror: &Mirror,
    robot: &str,
    source: super::Source,
) -> Result<(), Rejection> {
    let inner = mirror.lock();
    match inner.robots.get(robot) {
        Some(e) => foreign(
            e,
            robot,
            source,
            None,
            mirror.admission.require_announcement,
        ),
        None => admit_new(mirror, &inner, robot),
    }
}

/// A new entry for `robot`.
fn new_entry(robot: &str, header: &Header, inner: &mut super::Inner, now_ns: u64) -> Entry {
    let description = header.kind.description();
    let online = inner.online.contains(robot);
    Entry {
        state: TwinState {
            robot: robot.to_owned(),
            kind: header.kind,
            online,
            last_stamp_ns: 0,
            last_update_ns: 0,
            joints: MirroredJoints {
                names: description.joint_names(),
                position: description.home(),
                velocity: vec![0.0; description.joints.len()],
                effort: vec![0.0; description.joints.len()],
            },
            gripper: None,
            pose: None,
            twist: None,
            twin_pose: None,
            localisation: None,
            command_latency: None,
            motors: None,
            status: None,
            latency_ms: 0.0,
            counters: StreamCounters::default(),
            replayed: false,
            rail: None,
            task: inner.restored_tasks.remove(robot),
            sensor_fault: None,
        },
        last_seq: PerStream::default(),
        last_joints: None,
        last_rail: None,
        last_command_stamp: None,
        pose_filter: None,
        last_fix_seq: None,
        last_seq_ns: PerStream::default(),
        source: None,
        announced_ns: inner.announced.remove(robot).unwrap_or(now_ns),
        offline_since_ns: (!online).then_some(now_ns),
        implausible_run: 0,
    }
}

/// Counts an impossible reading of `entry`; at the admission's threshold the robot gets its
/// sensor fault (queued for the alarms).
fn implausible(
    entry: &mut Entry,
    events: &mut std::collections::VecDeque<super::SensorFaultEvent>,
    stream: Stream,
    why: &str,
    now_ns: u64,
    after: u64,
) -> bool {
    entry.implausible_run = entry.implausible_run.saturating_add(1);
    let c = &mut entry.state.counters;
    c.implausible = c.implausible.saturating_add(1);
    c.rejected = c.rejected.saturating_add(1);
    match &mut entry.state.sensor_fault {
        Some(f) => {
            f.refused = entry.implausible_run;
            why.clone_into(&mut f.reason);
            false
        }
        None if entry.implausible_run >= after => {
            let fault = SensorFault {
                since_ns: now_ns,
                stream: stream.as_str().to_owned(),
                reason: why.to_owned(),
                refused: entry.implausible_run,
            };
            entry.state.sensor_fault = Some(fault.clone());
            queue_event(events, &entry.state, Some(fault));
            true
        }
        None => false,
    }
}

fn queue_event(
    events: &mut std::collections::VecDeque<super::SensorFaultEvent>,
    state: &TwinState,
    fault: Option<SensorFault>,
) {
    if events.len() >= super::SENSOR_EVENTS_QUEUE {
        events.pop_front();
    }
    events.push_back(super::SensorFaultEvent {
        robot: state.robot.clone(),
        kind: state.kind,
        fault,
    });
}

/// Loss accounting from `seq`: a gap within the window (which grows with the time since the
/// stream's previous sample) is loss; a jump beyond it, or back, restarts the sequence.
fn account_seq(entry: &mut Entry, stream: Stream, seq: u64, now_ns: u64) -> (u64, bool) {
    let Some(last) = entry.last_seq[stream] else {
        return (0, false);
    };
    let elapsed_s = now_ns.saturating_sub(entry.last_seq_ns[stream]) / 1_000_000_000;
    let window = super::admission::SEQ_WINDOW
        .saturating_add(elapsed_s.saturating_mul(super::admission::SEQ_MAX_RATE_HZ));
    if seq > last.saturating_add(1) {
        let gap = seq - last - 1;
        if gap <= window {
            return (gap, false);
        }
        return (0, true);
    }
    (0, seq < last)
}

/// The `seq` accounting of one accepted sample on the robot's counters (loss, restarts, the
/// joints range): the gap counted lost, and whether the sequence restarted.
fn count_seq(
    entry: &mut Entry,
    late_joints_first: &mut std::collections::HashMap<String, u64>,
    stream: Stream,
    seq: u64,
    now_ns: u64,
) -> (u64, bool) {
    let (gap, reset) = account_seq(entry, stream, seq, now_ns);
    let c = &mut entry.state.counters;
    c.lost = c.lost.saturating_add(gap);
    if reset {
        c.seq_resets = c.seq_resets.saturating_add(1);
    }
    entry.last_seq[stream] = Some(seq);
    entry.last_seq_ns[stream] = now_ns;
    if stream == Stream::Joints {
        let first = match c.joints_seq {
            Some(r) if !reset => r.first,
            Some(_) => seq,
            None => late_joints_first
                .remove(&entry.state.robot)
                .map_or(seq, |late| late.min(seq)),
        };
        c.joints_seq = Some(SeqRange { first, last: seq });
    }
    (gap, reset)
}

/// Applies a checked document of `robot`; true when it is the first on its stream.
pub(super) fn apply(
    mirror: &Mirror,
    robot: &str,
    doc: &Telemetry,
    now_ns: u64,
    replayed: bool,
    source: super::Source,
) -> Result<bool, Rejection> {
    let header = doc.header();
    let stream = doc.stream();
    let description = header.kind.description();
    let skew_ns = u64::try_from(mirror.admission.clock_skew.as_nanos()).unwrap_or(u64::MAX);
    if header.stamp_ns > now_ns.saturating_add(skew_ns) {
        return Err(Rejection::FutureStamp {
            robot: robot.to_owned(),
            ahead_ms: (header.stamp_ns - now_ns) / 1_000_000,
            window_ms: skew_ns / 1_000_000,
        });
    }
    let mut woke = false;
    let result = (|| {
        let mut guard = mirror.lock();
        let inner = &mut *guard;
        if !inner.robots.contains_key(robot) {
            admit_new(mirror, inner, robot)?;
            let entry = new_entry(robot, header, inner, now_ns);
            inner.robots.insert(robot.to_owned(), entry);
        }
        let late_joints_first = &mut inner.late_joints_first;
        let events = &mut inner.sensor_events;
        let Some(entry) = inner.robots.get_mut(robot) else {
            unreachable!("inserted above")
        };
        if entry.state.kind != header.kind {
            entry.state.counters.rejected = entry.state.counters.rejected.saturating_add(1);
            return Err(Rejection::KindMismatch {
                robot: robot.to_owned(),
                known: entry.state.kind.to_string(),
                found: header.kind.to_string(),
            });
        }
        if let Err(e) = admit_source(
            entry,
            robot,
            source,
            now_ns,
            mirror.admission.require_announcement,
        ) {
            entry.state.counters.rejected = entry.state.counters.rejected.saturating_add(1);
            return Err(e);
        }
        if let Some(why) = mirror.admission.implausible(description, doc) {
            woke |= implausible(
                entry,
                events,
                stream,
                &why,
                now_ns,
                mirror.admission.sensor_fault_after,
            );
            return Err(Rejection::Implausible {
                robot: robot.to_owned(),
                stream,
                why,
            });
        }
        if matches!(stream, Stream::Joints | Stream::Gripper | Stream::Drive) {
            entry.implausible_run = 0;
            if entry.state.sensor_fault.take().is_some() {
                queue_event(events, &entry.state, None);
                woke = true;
            }
        }
        let first = entry.last_seq[stream].is_none();
        let (gap, reset) = count_seq(entry, late_joints_first, stream, header.seq, now_ns);
        inner.lost = inner.lost.saturating_add(gap);
        if reset {
            inner.seq_resets = inner.seq_resets.saturating_add(1);
        }
        entry.state.counters.received = entry.state.counters.received.saturating_add(1);
        inner.received = inner.received.saturating_add(1);
        apply_doc(entry, doc, header, now_ns);
        entry.state.replayed = replayed;
        // Latency runs from emission to the moment the mirror holds the new state; a stamp
        // older than the skew window (a replay, a recovered backlog, a wrong clock) is kept
        // out of the figures.
        let latency_ns = protocol::time::now_ns().saturating_sub(header.stamp_ns);
        entry.state.latency_ms = latency_ns as f64 / 1.0e6;
        let stale = latency_ns > skew_ns;
        if stale {
            inner.stale_stamps = inner.stale_stamps.saturating_add(1);
        }
        Ok((first, (!stale).then_some(latency_ns)))
    })();
    if woke {
        mirror.sensor_wake.notify_one();
    }
    let (first, latency_ns) = result?;
    if let Some(l) = latency_ns {
        mirror.record_latency(l);
    }
    Ok(first)
}

/// The twin's dead reckoning of a mobile robot: seed 001 eq. 6 from the wheel speeds of a
/// joints sample, over the time since the previous one (by control ticks when the control
/// rate is known, else by the edge's stamps), the prediction of its pose filter.
fn dead_reckon(e: &mut Entry, velocity: &[f64], tick: u64, stamp_ns: u64) {
    let Some(filter) = e.pose_filter.as_mut() else {
        e.last_joints = Some((tick, stamp_ns));
        return;
    };
    let Some((last_tick, last_stamp)) = e.last_joints.replace((tick, stamp_ns)) else {
        return;
    };
    let rate = e.state.status.as_ref().map_or(0.0, |s| s.control_rate_hz);
    let dt = if rate > 0.0 && tick > last_tick {
        (tick - last_tick) as f64 / rate
    } else {
        stamp_ns.saturating_sub(last_stamp) as f64 * 1e-9
    };
    if velocity.len() < 4 || !(dt > 0.0 && dt < 1.0) {
        return;
    }
    // Wheel joints: front_left, rear_left, front_right, rear_right.
    let left = 0.5 * (velocity[0] + velocity[1]);
    let right = 0.5 * (velocity[2] + velocity[3]);
    let twist = kinematics::diff_drive::DiffDrive::jackal().forward(left, right);
    filter.predict(twist, dt);
    e.state.twin_pose = Some(filter.pose());
}

/// Uncertainty of a pose estimate started at the first reported pose of a robot that sends
/// no localisation fixes: position m, heading rad.
const UNFIXED_START_SIGMA: (f64, f64) = (0.05, 0.05);

/// The twin's localisation of a mobile robot from one drive sample: the filter starts at the
/// first fix (or at the first reported pose of a robot that sends none) and takes every fix
/// once (a sample delivered twice, by recovery, is not fused twice).
fn localise(e: &mut Entry, d: &protocol::messages::telemetry::DriveState) {
    use kinematics::localisation::{OdometryNoise, PoseFilter};
    let seq = d.header.seq;
    let fresh = e.last_fix_seq.is_none_or(|last| seq > last);
    let fix = d.fix.filter(|_| fresh);
    if fix.is_some() {
        e.last_fix_seq = Some(seq);
    }
    let loc = e.state.localisation.get_or_insert_with(Default::default);
    match (e.pose_filter.as_mut(), fix) {
        (None, Some(fix)) => {
            e.pose_filter = Some(PoseFilter::at(fix, OdometryNoise::default()));
            loc.fixes += 1;
        }
        (None, None) => {
            let (sxy, sh) = UNFIXED_START_SIGMA;
            e.pose_filter = Some(PoseFilter::new(d.pose, sxy, sh, OdometryNoise::default()));
        }
        (Some(filter), Some(fix)) => {
            loc.last_innovation_m = filter.correct(fix);
            loc.fixes += 1;
        }
        (Some(_), None) => {}
    }
    if let Some(filter) = &e.pose_filter {
        e.state.twin_pose = Some(filter.pose());
        (loc.sigma_xy_m, loc.sigma_heading_rad) = filter.sigma();
    }
}

/// Weight of the newest sample in the rail's smoothed acceleration (an exponential average of
/// the velocity's differences).
const RAIL_ACCEL_SMOOTHING: f64 = 0.3;

/// The index of the rail joint of a kind with one.
fn rail_index(kind: protocol::RobotKind) -> Option<usize> {
    let d = kind.description();
    let rail = d.rail.as_ref()?;
    d.joints.iter().position(|j| j.name == rail.joint)
}

/// Copies a checked document into the mirrored state.
fn apply_doc(e: &mut Entry, doc: &Telemetry, header: &Header, now_ns: u64) {
    let mobile = e.state.kind.description().is_mobile();
    if let (true, Telemetry::Joints(j)) = (mobile, doc) {
        dead_reckon(e, &j.velocity, header.tick, header.stamp_ns);
    }
    let s = &mut e.state;
    s.last_stamp_ns = s.last_stamp_ns.max(header.stamp_ns);
    s.last_update_ns = now_ns;
    match doc {
        Telemetry::Joints(j) => {
            if let Some(i) = rail_index(s.kind) {
                let (p, v) = (j.position[i], j.velocity[i]);
                let raw = match e.last_rail {
                    Some((t, v0)) if header.stamp_ns > t => {
                        (v - v0) / ((header.stamp_ns - t) as f64 * 1e-9)
                    }
                    _ => 0.0,
                };
                let a = s.rail.map_or(raw, |r| {
                    RAIL_ACCEL_SMOOTHING * raw + (1.0 - RAIL_ACCEL_SMOOTHING) * r.acceleration_m_s2
                });
                e.last_rail = Some((header.stamp_ns, v));
                s.rail = Some(protocol::messages::wiring::RailMotion {
                    position_m: p,
                    velocity_m_s: v,
                    acceleration_m_s2: a,
                });
            }
            s.joints.position.clone_from(&j.position);
            s.joints.velocity.clone_from(&j.velocity);
            s.joints.effort.clone_from(&j.effort);
        }
        Telemetry::Gripper(g) => {
            s.gripper = Some(MirroredGripper {
                opening_pct: g.opening_pct,
                current_ma: g.current_ma,
                gripping: g.gripping,
                cable_diameter_mm: g.cable_diameter_mm,
                commanded_pct: g.commanded_pct,
            });
        }
        Telemetry::Drive(d) => {
            localise(e, d);
            let s = &mut e.state;
            if let Some(c) = d.command_stamp_ns {
                if e.last_command_stamp != Some(c) {
                    e.last_command_stamp = Some(c);
                    let ms = protocol::time::now_ns().saturating_sub(c) as f64 * 1e-6;
                    s.command_latency
                        .get_or_insert_with(Default::default)
                        .add(ms);
                }
            }
            s.pose = Some(d.pose);
            s.twist = Some(d.twist);
            // In place: a mirror of a large fleet copies every drive sample's motors.
            match &mut s.motors {
                Some(m) => m.clone_from(&d.motors),
                None => s.motors = Some(d.motors.clone()),
            }
        }
        Telemetry::Status(st) => {
            s.status = Some(MirroredStatus {
                mode: st.mode,
                estop: st.estop,
                estop_reason: st.estop_reason.clone(),
                tick: st.tick,
                control_rate_hz: st.control_rate_hz,
                trajectory: st.trajectory.clone(),
                faults: st.faults.clone(),
            });
        }
        Telemetry::Events(e) => {
            tracing::debug!(robot = %e.header.robot, code = %e.code, "{}", e.message);
        }
    }
}
