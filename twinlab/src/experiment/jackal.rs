//! The jackal's experiments of seed 001, through the mesh.
//!
//! * `jackal-infinity`: the robot is driven along a figure-of-eight at 0.5 m/s (a straight run,
//!   then a left and a right loop, repeated) by twist commands; every 50 ms the twin's own pose
//!   of the robot (eq. 6 dead reckoning of the mirrored wheel speeds, no slip) is compared with
//!   the robot's tracked pose (the emulator's ground truth, which slips). Position and heading
//!   errors over time, in the straight and the turning segments, histograms as PNG (seed 001
//!   Figures 7 and 8).
//! * `jackal-a-b`: virtual controls real (seed 001 Table 5): the twin's drive service plans
//!   the floor path from A(1,1) to B(8,8) around the two cylinders and tracks it by pure
//!   pursuit on the mirrored pose with twist commands; lateral deviation, completion,
//!   clearance, mean speed; and the command-to-mirror latency the twin measured meanwhile.

use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::{bail, Context};
use kinematics::diff_drive::wrap_angle;
use meshlink::publish::TwistStream;
use meshlink::query::get_one;
use protocol::keys;
use protocol::messages::telemetry::Pose2D;
use protocol::messages::twin::{DriveReply, DriveRequest, TwinState};
use serde_json::json;

use crate::{table, Ctx};

/// The control period of the experiments' command loops.
const PERIOD: Duration = Duration::from_millis(50);

async fn state(ctx: &Ctx, robot: &str) -> anyhow::Result<TwinState> {
    get_one::<TwinState>(&ctx.session, &keys::twin_state(robot), ctx.timeout)
        .await
        .with_context(|| format!("state of `{robot}`"))
}

/// `twin` moved into the frame where `twin0` coincides with `real0` (`frame`): the twin's
/// dead reckoning restarted at the robot's pose when the experiment starts. `None` for a twin
/// that fuses the robot's localisation fixes: its estimate is in the world frame already.
fn aligned(twin: Pose2D, frame: Option<(Pose2D, Pose2D)>) -> Pose2D {
    let Some((twin0, real0)) = frame else {
        return twin;
    };
    let (dx, dy) = (twin.x - twin0.x, twin.y - twin0.y);
    let (s, c) = (-twin0.heading).sin_cos();
    let (rx, ry) = (c * dx - s * dy, s * dx + c * dy);
    let (s, c) = real0.heading.sin_cos();
    Pose2D {
        x: real0.x + c * rx - s * ry,
        y: real0.y + s * rx + c * ry,
        heading: wrap_angle(real0.heading + twin.heading - twin0.heading),
    }
}

/// The figure-of-eight: `(linear, angular, segment)` at `t` s: a straight run, then a left
/// loop, a short straight, a right loop, a short straight, and so on.
fn infinity_script(t: f64, speed: f64, radius: f64, straight_s: f64) -> (f64, f64, &'static str) {
    const LINK_S: f64 = 3.0;
    if t < straight_s {
        return (speed, 0.0, "straight");
    }
    let loop_s = std::f64::consts::TAU * radius / speed;
    let period = loop_s + LINK_S;
    let k = ((t - straight_s) / period) as u64;
    let into = (t - straight_s) - k as f64 * period;
    if into >= loop_s {
        return (speed, 0.0, "straight");
    }
    let w = speed / radius;
    if k.is_multiple_of(2) {
        (speed, w, "turning")
    } else {
        (speed, -w, "turning")
    }
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

/// One sample of the infinity run: (t, position error m, heading error rad, segment, settled).
type Row = (f64, f64, f64, &'static str, bool);

/// The three PNGs of the infinity run.
fn write_plots(
    out_dir: &Path,
    rows: &[Row],
    (se, te): (&[f64], &[f64]),
    (sh, th): (&[f64], &[f64]),
) -> anyhow::Result<Vec<std::path::PathBuf>> {
    let cm = |v: &[f64]| v.iter().map(|x| x * 100.0).collect::<Vec<f64>>();
    let hist_pos = out_dir.join("jackal-infinity-position-error.png");
    plots::histograms(
        &hist_pos,
        "Position error, twin (eq. 6, no slip) vs robot",
        "position error, cm",
        &[("straight", &cm(se)), ("turning", &cm(te))],
        30,
    )?;
    let hist_head = out_dir.join("jackal-infinity-heading-error.png");
    plots::histograms(
        &hist_head,
        "Heading error, twin vs robot",
        "heading error, degrees",
        &[("straight", sh), ("turning", th)],
        30,
    )?;
    let series = out_dir.join("jackal-infinity-error-over-time.png");
    let pos_t: Vec<(f64, f64)> = rows.iter().map(|r| (r.0, r.1 * 100.0)).collect();
    let head_t: Vec<(f64, f64)> = rows.iter().map(|r| (r.0, r.2.to_degrees())).collect();
    plots::lines(
        &series,
        "Twin vs robot over time (figure-of-eight, 0.5 m/s)",
        "time, s",
        "error (cm, degrees)",
        &[("position, cm", &pos_t), ("heading, degrees", &head_t)],
    )?;
    Ok(vec![hist_pos, hist_head, series])
}

/// Errors of the infinity run: (position m, heading degrees) per set of samples.
struct Errors<'a> {
    all: (&'a [f64], &'a [f64]),
    initial: (&'a [f64], &'a [f64]),
    straight: (&'a [f64], &'a [f64]),
    turning: (&'a [f64], &'a [f64]),
}

fn print_infinity(e: &Errors<'_>, straight_s: f64) {
    let mut t = table(&["seed 001, Figures 7-8", "seed", "twinmesh"]);
    t.add_row(vec![
        "max position error".into(),
        "12.0 cm".into(),
        format!("{:.1} cm", max(e.all.0) * 100.0),
    ]);
    t.add_row(vec![
        "max heading error".into(),
        "6.7 deg".into(),
        format!("{:.1} deg", max(e.all.1)),
    ]);
    t.add_row(vec![
        format!("initial straight run ({straight_s:.0} s): position MAE"),
        "< 2 cm (0-20 s)".into(),
        format!("{:.2} cm", mean(e.initial.0) * 100.0),
    ]);
    t.add_row(vec![
        "initial straight run: heading MAE".into(),
        "< 2 deg".into(),
        format!("{:.2} deg", mean(e.initial.1)),
    ]);
    t.add_row(vec![
        "straight segments: position MAE / heading MAE".into(),
        "peak at 0.6 cm".into(),
        format!(
            "{:.2} cm / {:.2} deg",
            mean(e.straight.0) * 100.0,
            mean(e.straight.1)
        ),
    ]);
    t.add_row(vec![
        "turning segments: position MAE / heading MAE".into(),
        "larger (slip)".into(),
        format!(
            "{:.2} cm / {:.2} deg",
            mean(e.turning.0) * 100.0,
            mean(e.turning.1)
        ),
    ]);
    println!("{t}");
}

/// `twinctl experiment jackal-infinity`.
pub async fn infinity(
    ctx: &Ctx,
    robot: &str,
    duration_s: f64,
    out_dir: &Path,
) -> anyhow::Result<()> {
    let (speed, radius, straight_s) = (0.5, 1.5, 8.0_f64.min(duration_s / 4.0));
    let first = state(ctx, robot).await?;
    let (Some(real0), Some(twin0)) = (first.pose, first.twin_pose) else {
        bail!("`{robot}` has no mirrored pose yet (is it a jackal, and online?)");
    };
    let frame = (first.localisation.is_none_or(|l| l.fixes == 0)).then_some((twin0, real0));
    let publisher =
        TwistStream::open(&ctx.session, robot, "twinctl-experiment", 0.3, ctx.timeout).await?;
    let start = Instant::now();
    let mut next = tokio::time::Instant::now();
    // (t, position error m, heading error rad, segment, settled in the segment)
    let mut rows: Vec<Row> = Vec::new();
    let mut segment: (f64, &str, i8) = (0.0, "straight", 0);
    eprintln!("driving `{robot}` along the figure-of-eight for {duration_s:.0} s");
    while start.elapsed().as_secs_f64() < duration_s {
        let t = start.elapsed().as_secs_f64();
        let (v, w, seg) = infinity_script(t, speed, radius, straight_s);
        let turn = if w > 0.0 {
            1
        } else if w < 0.0 {
            -1
        } else {
            0
        };
        if (seg, turn) != (segment.1, segment.2) {
            segment = (t, seg, turn);
        }
        publisher.send(v, w).await?;
        let st = state(ctx, robot).await?;
        if let (Some(real), Some(tw)) = (st.pose, st.twin_pose) {
            let twin = aligned(tw, frame);
            let e = (real.x - twin.x).hypot(real.y - twin.y);
            let h = wrap_angle(real.heading - twin.heading).abs();
            // A segment's first second is a transition (the base accelerates into the turn).
            rows.push((t, e, h, seg, t - segment.0 > 1.0));
        }
        next += PERIOD;
        tokio::time::sleep_until(next).await;
    }
    publisher.send(0.0, 0.0).await?;
    if rows.is_empty() {
        bail!("no pose samples from `{robot}`");
    }
    let pick = |seg: &str, col: usize| -> Vec<f64> {
        rows.iter()
            .filter(|r| r.3 == seg && r.4)
            .map(|r| if col == 1 { r.1 } else { r.2.to_degrees() })
            .collect()
    };
    let all_e: Vec<f64> = rows.iter().map(|r| r.1).collect();
    let all_h: Vec<f64> = rows.iter().map(|r| r.2.to_degrees()).collect();
    let initial: Vec<&Row> = rows.iter().filter(|r| r.0 < straight_s).collect();
    let init_e: Vec<f64> = initial.iter().map(|r| r.1).collect();
    let init_h: Vec<f64> = initial.iter().map(|r| r.2.to_degrees()).collect();
    let (se, sh, te, th) = (
        pick("straight", 1),
        pick("straight", 2),
        pick("turning", 1),
        pick("turning", 2),
    );
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let plots = write_plots(out_dir, &rows, (&se, &te), (&sh, &th))?;
    let stats = |e: &[f64], h: &[f64]| {
        json!({"n": e.len(), "position_mae_m": mean(e), "position_max_m": max(e),
               "heading_mae_deg": mean(h), "heading_max_deg": max(h)})
    };
    let summary = json!({
        "experiment": "jackal-infinity", "robot": robot, "duration_s": duration_s,
        "speed_m_s": speed, "loop_radius_m": radius, "samples": rows.len(), "localised": frame.is_none(),
        "all": stats(&all_e, &all_h),
        "initial_straight": stats(&init_e, &init_h),
        "straight": stats(&se, &sh),
        "turning": stats(&te, &th),
        "plots": plots,
    });
    let seed = json!({"max_position_error_m": 0.12, "max_heading_error_deg": 6.7,
        "initial_straight": {"position_mae_m_below": 0.02, "heading_mae_deg_below": 2.0},
        "straight_position_error_peak_m": 0.006, "duration_s": 200});
    if ctx.json {
        println!("{}", json!({"summary": summary, "seed": seed}));
        return Ok(());
    }
    print_infinity(
        &Errors {
            all: (&all_e, &all_h),
            initial: (&init_e, &init_h),
            straight: (&se, &sh),
            turning: (&te, &th),
        },
        straight_s,
    );
    println!(
        "plots: {}",
        plots
            .iter()
            .map(|p| p.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}

fn print_table_5(s: &serde_json::Value) {
    let f = |k: &str| s[k].as_f64().unwrap_or(f64::NAN);
    let l = |k: &str| {
        s["command_to_mirror_latency_ms"][k]
            .as_f64()
            .unwrap_or(f64::NAN)
    };
    let mut t = table(&["seed 001, Table 5", "seed", "twinmesh"]);
    t.add_row(vec![
        "virtual controls real: average deviation".into(),
        "0.15 m".into(),
        format!(
            "{:.3} m (max {:.3} m)",
            f("mean_lateral_deviation_m"),
            f("max_lateral_deviation_m")
        ),
    ]);
    t.add_row(vec![
        "completed A(1,1) -> B(8,8)".into(),
        "yes".into(),
        format!(
            "{} ({:.1} s, {} waypoints)",
            s["completed"],
            f("duration_s"),
            s["waypoints"]
        ),
    ]);
    t.add_row(vec![
        "obstacles avoided (min clearance vs 0.34 m radius)".into(),
        "yes".into(),
        format!("{} ({:.3} m)", s["obstacles_avoided"], f("min_clearance_m")),
    ]);
    t.add_row(vec![
        "mean speed".into(),
        "-".into(),
        format!("{:.2} m/s", f("mean_speed_m_s")),
    ]);
    t.add_row(vec![
        "steered on the twin's estimate: its max error".into(),
        "-".into(),
        format!("{:.3} m", f("max_localisation_error_m")),
    ]);
    t.add_row(vec![
        "command -> mirror latency (mean / min / max / std)".into(),
        "162 ms (manual -> virtual)".into(),
        format!(
            "{:.1} / {:.1} / {:.1} / {:.1} ms",
            l("mean"),
            l("min"),
            l("max"),
            l("std")
        ),
    ]);
    println!("{t}");
}

/// `twinctl experiment jackal-a-b`: the twin's drive service (`twin/<robot>/drive`) plans
/// the path from the robot to B(8,8) and tracks it; this reports its answer next to seed 001's
/// Table 5, with the command-to-mirror latency the twin measured meanwhile.
pub async fn a_to_b(ctx: &Ctx, robot: &str, timeout_s: f64) -> anyhow::Result<()> {
    let first = state(ctx, robot).await?;
    if first.pose.is_none() {
        bail!("`{robot}` has no mirrored pose yet (is it a jackal, and online?)");
    }
    let latency_before = first.command_latency.map_or(0, |l| l.count);
    let request = DriveRequest {
        goal_m: [8.0, 8.0],
        speed_m_s: Some(0.5),
        timeout_s: Some(timeout_s),
    };
    let reply: DriveReply = meshlink::query::call(
        &ctx.session,
        &keys::twin_drive(robot),
        &request,
        Duration::from_secs_f64(timeout_s + 10.0),
    )
    .await
    .with_context(|| format!("driving `{robot}` to B through the twin"))?;
    let after = state(ctx, robot).await?;
    let lat = after.command_latency.unwrap_or_default();
    let summary = json!({
        "experiment": "jackal-a-b", "robot": robot, "completed": reply.completed,
        "waypoints": reply.path_m.len(), "duration_s": reply.duration_s,
        "final_distance_to_b_m": reply.final_distance_m,
        "mean_lateral_deviation_m": reply.mean_lateral_deviation_m,
        "max_lateral_deviation_m": reply.max_lateral_deviation_m,
        "min_clearance_m": reply.min_clearance_m, "robot_radius_m": reply.robot_radius_m,
        "obstacles_avoided": reply.min_clearance_m > reply.robot_radius_m,
        "mean_speed_m_s": reply.mean_speed_m_s,
        "max_localisation_error_m": reply.max_localisation_error_m,
        "command_to_mirror_latency_ms": {"count": lat.count.saturating_sub(latency_before),
            "mean": lat.mean_ms, "min": lat.min_ms, "max": lat.max_ms, "std": lat.std_ms},
    });
    let seed = json!({"average_deviation_m": 0.15, "robot_radius_m": 0.34,
        "manual_to_virtual_latency_ms": 162.0});
    if ctx.json {
        println!("{}", json!({"summary": summary, "seed": seed}));
    } else {
        print_table_5(&summary);
    }
    if !reply.completed {
        bail!("the jackal did not reach B within {timeout_s:.0} s");
    }
    Ok(())
}
