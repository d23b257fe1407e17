//! `twin/<robot>/estop`, `twist`, `gripper`, `mode` and `fault`: the twin's command services.
//!
//! On a secured mesh only twin-core (and the `maintenance` identity) may put on
//! `fleet/*/cmd/**` (`deploy/secure.py`), so an operator commands a robot through these
//! services: the query payload is the command document itself (`twinmesh.estop`,
//! `twinmesh.twist`, ...); the twin checks it against the robot it mirrors and forwards it
//! with its own issuer (`<twin> for <asker>`; the asker's stamp is kept, so the twin's
//! command-to-mirror latency still counts from the operator's emission) and answers with a
//! `twinmesh.command_reply`. Every forwarded command is logged. Motions go through
//! `twin/<robot>/execute` (planned or given, rehearsed, watched), a drive to a floor goal
//! through `twin/<robot>/drive`.
//!
//! The e-stop goes out at priority `RealTime` whatever the twin knows of the robot (an unknown
//! or offline robot included), and is answered when the robot's controller reports the e-stop
//! engaged (or released), within the query's `timeout_ms` (default 2000). The others need a
//! robot the twin mirrors online and not replayed, of a kind the command applies to, and are
//! answered once sent: what the controller did with them is on the robot's events.
//!
//! Errors: `bad_request`, `bad_parameters`, `unknown_robot`, `offline`, `replayed`,
//! `not_mobile` (twist, fault), `no_gripper`, `not_sent` (no controller subscribes to the
//! robot's commands), `not_acknowledged` (an e-stop sent but not confirmed in time).

use std::sync::Arc;
use std::time::{Duration, Instant};

use meshlink::publish::send_command;
use protocol::keys::{self, ParsedKey};
use protocol::messages::command::CommandKind;
use protocol::messages::control::{CommandOutcome, CommandReply};
use protocol::messages::telemetry::{ControllerStatus, Stream};
use protocol::{Command, ErrorCode};
use zenoh::key_expr::KeyExpr;
use zenoh::Session;

use super::{encode_reply, error_reply, parse_parameters, unknown_robot, ServiceReply};
use crate::mirror::Mirror;

/// How long a command waits for the robot's command subscriber.
const SEND_TIMEOUT: Duration = Duration::from_secs(2);
/// How long an e-stop waits for the controller's confirmation unless the query says.
const DEFAULT_CONFIRM_MS: u64 = 2000;
/// The longest confirmation wait a query may ask for.
const MAX_CONFIRM_MS: u64 = 60_000;

/// The command services: the twin's session (commands) and mirror (checks), and the issuer
/// it writes in the commands it forwards.
#[derive(Debug, Clone)]
pub struct Commander {
    /// The twin's session.
    pub session: Session,
    /// The mirror.
    pub mirror: Arc<Mirror>,
    /// The twin's issuer name.
    pub issuer: String,
}

impl Commander {
    /// Answers one `twin/<robot>/<command>` query.
    pub async fn answer(
        &self,
        key_expr: &KeyExpr<'_>,
        parameters: &str,
        payload: Option<&[u8]>,
    ) -> ServiceReply {
        match self.run(key_expr, parameters, payload).await {
            Ok(r) | Err(r) => r,
        }
    }

    async fn run(
        &self,
        key_expr: &KeyExpr<'_>,
        parameters: &str,
        payload: Option<&[u8]>,
    ) -> Result<ServiceReply, ServiceReply> {
        let (robot, kind) = target(key_expr.as_str())?;
        let confirm_ms = confirm_ms(kind, parameters)?;
        let Some(bytes) = payload.filter(|p| !p.is_empty()) else {
            return Err(error_reply(
                ErrorCode::BadRequest,
                format!(
                    "`{kind}` needs the command document as the payload (see the key-space \
                     reference's example of it)"
                ),
            ));
        };
        let mut command = Command::decode(kind, bytes)
            .map_err(|e| error_reply(ErrorCode::BadRequest, e.to_string()))?;
        if kind != CommandKind::Estop {
            self.check(robot, &command)?;
        }
        let issuer = format!("{} for {}", self.issuer, command.header().issuer);
        set_issuer(&mut command, &issuer);
        tracing::info!(robot, command = %kind, issuer, "forwarding a command");
        // Subscribed before the e-stop is sent: the confirming status cannot be missed.
        let status = if kind == CommandKind::Estop {
            Some(
                self.session
                    .declare_subscriber(keys::telemetry(robot, Stream::Status))
                    .await
                    .map_err(|e| error_reply(ErrorCode::Internal, e.to_string()))?,
            )
        } else {
            None
        };
        let sent = Instant::now();
        send_command(&self.session, robot, &command, SEND_TIMEOUT)
            .await
            .map_err(|e| {
                tracing::warn!(robot, command = %kind, "not sent: {e}");
                error_reply(
                    ErrorCode::NotSent,
                    format!("`{kind}` to `{robot}` not sent: {e}"),
                )
            })?;
        let reply = |outcome, confirmed_tick, message: String| {
            encode_reply(
                &keys::twin_command(robot, kind),
                &CommandReply {
                    robot: robot.to_owned(),
                    command: kind,
                    outcome,
                    confirmed_tick,
                    after_ms: sent.elapsed().as_secs_f64() * 1e3,
                    issuer: issuer.clone(),
                    message,
                },
            )
        };
        let (Some(status), Command::Estop(estop)) = (status, &command) else {
            return Ok(reply(
                CommandOutcome::Sent,
                None,
                format!("{kind} command sent to {robot}"),
            ));
        };
        let what = if estop.engage { "engaged" } else { "released" };
        let deadline = sent + Duration::from_millis(confirm_ms);
        while let Some(left) = deadline.checked_duration_since(Instant::now()) {
            let Ok(Ok(sample)) = tokio::time::timeout(left, status.recv_async()).await else {
                break;
            };
            let Ok(s) = protocol::decode::<ControllerStatus>(&sample.payload().to_bytes()) else {
                continue;
            };
            if s.estop == estop.engage {
                tracing::info!(robot, tick = s.tick, "e-stop {what}, confirmed");
                return Ok(reply(
                    CommandOutcome::Confirmed,
                    Some(s.tick),
                    format!("e-stop {what} on {robot} (controller tick {})", s.tick),
                ));
            }
        }
        tracing::warn!(robot, "e-stop sent, not confirmed within {confirm_ms} ms");
        Err(error_reply(
            ErrorCode::NotAcknowledged,
            format!(
                "e-stop sent to `{robot}` but its controller did not confirm within \
                 {confirm_ms} ms; is the robot online?"
            ),
        ))
    }

    /// A command other than the e-stop goes only to a robot the twin mirrors, online and not
    /// replayed, that has what the command moves.
    fn check(&self, robot: &str, command: &Command) -> Result<(), ServiceReply> {
        let state = self
            .mirror
            .state(robot)
            .ok_or_else(|| unknown_robot(&self.mirror, robot))?;
        crate::execute::dispatchable(robot, &state)?;
        let description = state.kind.description();
        match command {
            // An arm joint's fault goes to an arm that has the joint.
            Command::Fault(f) if f.joint.is_some() => match &f.joint {
                Some(j)
                    if description.is_mobile()
                        || !description.joints.iter().any(|s| s.name == j.joint) =>
                {
                    Err(error_reply(
                        ErrorCode::BadRequest,
                        format!(
                            "robot `{robot}` is a {} with no arm joint `{}` (its joints: {})",
                            state.kind,
                            j.joint,
                            description.joint_names().join(", ")
                        ),
                    ))
                }
                _ => Ok(()),
            },
            Command::Twist(_) | Command::Fault(_) if !description.is_mobile() => Err(error_reply(
                ErrorCode::NotMobile,
                format!(
                    "robot `{robot}` is a {}: it has no mobile base (`{}` commands a \
                         jackal's drive)",
                    state.kind,
                    command.kind()
                ),
            )),
            Command::Gripper(_) if description.gripper.is_none() => Err(error_reply(
                ErrorCode::NoGripper,
                format!("robot `{robot}` ({}) has no gripper", state.kind),
            )),
            _ => Ok(()),
        }
    }
}

/// The robot and the command kind of a `twin/<robot>/<command>` key.
fn target(key: &str) -> Result<(&str, CommandKind), ServiceReply> {
    let (robot, service) = match keys::parse(key) {
        Some(ParsedKey::TwinService { robot, service }) if !robot.contains('*') => (robot, service),
        _ => {
            return Err(error_reply(
                ErrorCode::BadRequest,
                format!(
                    "a command service answers for one robot: twin/<robot>/<command>, not {key}"
                ),
            ))
        }
    };
    match CommandKind::parse(service) {
        Some(kind) if keys::TWIN_COMMAND_KINDS.contains(&kind) => Ok((robot, kind)),
        _ => Err(error_reply(
            ErrorCode::BadRequest,
            format!(
                "`{service}` is not a command the twin forwards (estop, twist, gripper, mode, \
                 fault; a trajectory goes through twin/<robot>/execute)"
            ),
        )),
    }
}

/// The e-stop's `timeout_ms` parameter; the other commands take none.
fn confirm_ms(kind: CommandKind, parameters: &str) -> Result<u64, ServiceReply> {
    let allowed: &[&str] = if kind == CommandKind::Estop {
        &["timeout_ms"]
    } else {
        &[]
    };
    let parsed = parse_parameters(parameters, allowed)
        .map_err(|e| error_reply(ErrorCode::BadParameters, e))?;
    match parsed.first() {
        None => Ok(DEFAULT_CONFIRM_MS),
        Some((_, v)) => match v.parse::<u64>() {
            Ok(ms) if (1..=MAX_CONFIRM_MS).contains(&ms) => Ok(ms),
            _ => Err(error_reply(
                ErrorCode::BadParameters,
                format!("timeout_ms=`{v}` must be a whole number of ms, 1 to {MAX_CONFIRM_MS}"),
            )),
        },
    }
}

/// Writes `issuer` in the command's header.
fn set_issuer(command: &mut Command, issuer: &str) {
    let header = match command {
        Command::Trajectory(d) => &mut d.header,
        Command::Twist(d) => &mut d.header,
        Command::Gripper(d) => &mut d.header,
        Command::Estop(d) => &mut d.header,
        Command::Mode(d) => &mut d.header,
        Command::Fault(d) => &mut d.header,
    };
    issuer.clone_into(&mut header.issuer);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn code(r: &ServiceReply) -> ErrorCode {
        let ServiceReply::Err(bytes) = r else {
            panic!("not an error: {r:?}");
        };
        protocol::decode::<protocol::messages::twin::ErrorReply>(bytes)
            .unwrap()
            .code
    }

    #[test]
    fn keys_and_parameters_are_checked() {
        assert_eq!(
            target("twin/r-1/estop").unwrap(),
            ("r-1", CommandKind::Estop)
        );
        assert_eq!(
            target("twin/r-1/fault").unwrap(),
            ("r-1", CommandKind::Fault)
        );
        assert_eq!(
            code(&target("twin/*/estop").unwrap_err()),
            ErrorCode::BadRequest
        );
        // A trajectory is the executor's: plan, rehearsal and watch apply.
        assert_eq!(
            code(&target("twin/r-1/trajectory").unwrap_err()),
            ErrorCode::BadRequest
        );
        assert_eq!(
            confirm_ms(CommandKind::Estop, "").unwrap(),
            DEFAULT_CONFIRM_MS
        );
        assert_eq!(
            confirm_ms(CommandKind::Estop, "timeout_ms=30000").unwrap(),
            30_000
        );
        for bad in [
            "timeout_ms=0",
            "timeout_ms=x",
            "timeout_ms=600000",
            "wait=1",
        ] {
            assert_eq!(
                code(&confirm_ms(CommandKind::Estop, bad).unwrap_err()),
                ErrorCode::BadParameters,
                "{bad}"
            );
        }
        assert_eq!(
            code(&confirm_ms(CommandKind::Twist, "timeout_ms=5").unwrap_err()),
            ErrorCode::BadParameters
        );
    }

    #[test]
    fn the_forwarded_command_names_the_twin_and_the_asker() {
        let mut c = Command::decode(
            CommandKind::Estop,
            br#"{"schema":"twinmesh.estop","version":1,"header":{"issuer":"twinctl","stamp_ns":7},"engage":true,"reason":"r"}"#,
        )
        .unwrap();
        set_issuer(&mut c, "twin-core for twinctl");
        assert_eq!(c.header().issuer, "twin-core for twinctl");
        assert_eq!(c.header().stamp_ns, 7, "the asker's stamp is kept");
    }
}
