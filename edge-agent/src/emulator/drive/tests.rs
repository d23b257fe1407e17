//! The drive emulator's physics, sensors, faults and bench episodes.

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

fn bench_run(fault: DriveFault, severity: f64, e: BenchEpisode, ticks: usize) -> Vec<DriveReading> {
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
