//! `twinctl diagnosis` and `twinctl clamp`: the twin's model-based services.

use protocol::keys;
use protocol::messages::analytics::{ClampReply, ClampRequest, Diagnosis};

use crate::Ctx;

/// `twinctl diagnosis`
#[derive(Debug, clap::Args)]
pub struct DiagnosisArgs {
    /// Robot id (a jackal), or `*` for every diagnosed robot.
    robot: String,
}

pub async fn diagnosis(ctx: &Ctx, args: &DiagnosisArgs) -> anyhow::Result<()> {
    let key = keys::twin_diagnosis(&args.robot);
    let replies = meshlink::query::get::<Diagnosis>(&ctx.session, &key, ctx.timeout).await?;
    let mut any = false;
    for r in replies {
        match r {
            meshlink::query::Reply::Doc { doc, .. } => {
                any = true;
                if ctx.json {
                    println!("{}", String::from_utf8_lossy(&protocol::encode(&doc)?));
                } else {
                    let p: Vec<String> = doc
                        .probabilities
                        .iter()
                        .enumerate()
                        .map(|(k, p)| format!("F{k} {p:.2}"))
                        .collect();
                    println!(
                        "{}: {:?} (this window {:?}; {}) after {} windows, {} v{}",
                        doc.robot,
                        doc.fault,
                        doc.window_class,
                        p.join(" "),
                        doc.windows,
                        doc.model,
                        doc.model_version
                    );
                }
            }
            meshlink::query::Reply::Error(e) => anyhow::bail!("{}: {}", e.code, e.message),
            meshlink::query::Reply::Undecodable { key, error } => {
                anyhow::bail!("undecodable reply on {key}: {error}");
            }
        }
    }
    if !any {
        anyhow::bail!(
            "no diagnosis for `{}`: is twin-core running with a drive-faults model deployed, and is a jackal driving?",
            args.robot
        );
    }
    Ok(())
}

/// `twinctl clamp`
#[derive(Debug, clap::Args)]
pub struct ClampArgs {
    /// Robot id (a wiring robot).
    robot: String,
    /// Cable diameter, mm.
    #[arg(long)]
    cable_mm: f64,
    /// Margin below the damage current, mA (default 5).
    #[arg(long)]
    margin_ma: Option<f64>,
}

pub async fn clamp(ctx: &Ctx, args: &ClampArgs) -> anyhow::Result<()> {
    let req = ClampRequest {
        cable_diameter_mm: args.cable_mm,
        margin_ma: args.margin_ma,
    };
    let r: ClampReply = meshlink::query::call(
        &ctx.session,
        &keys::twin_clamp(&args.robot),
        &req,
        ctx.timeout,
    )
    .await?;
    if ctx.json {
        println!("{}", String::from_utf8_lossy(&protocol::encode(&r)?));
    } else {
        println!(
            "{}: open to {:.1} % for a {} mm cable: predicted {:.1} mA (damage level {} mA - margin {} mA; gripper-current v{})",
            args.robot,
            r.opening_pct,
            args.cable_mm,
            r.predicted_current_ma,
            r.damage_current_ma,
            r.margin_ma,
            r.model_version
        );
    }
    Ok(())
}
