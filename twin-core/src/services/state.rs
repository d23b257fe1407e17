//! `twin/<robot>/state`: the mirrored state of one robot, or of every robot matching a
//! wildcard (one reply per robot).
//!
//! Parameters (optional, `;`-separated): `kind=<wiring7|jackal|jetcobot|ur5>` and
//! `online=<true|false>` filter a wildcard query.

use protocol::keys;
use protocol::ErrorCode;
use protocol::RobotKind;
use zenoh::key_expr::KeyExpr;

use super::{error_reply, parse_parameters, unknown_robot, ServiceReply};
use crate::mirror::Mirror;

/// Answers a state query for `key_expr` with `parameters`.
/// Only robots `owns` accepts are answered (a sharded instance's own).
#[must_use]
pub fn answer(
    mirror: &Mirror,
    key_expr: &KeyExpr<'_>,
    parameters: &str,
    owns: impl Fn(&str) -> bool,
) -> Vec<ServiceReply> {
    let params = match parse_parameters(parameters, &["kind", "online"]) {
        Ok(p) => p,
        Err(e) => return vec![error_reply(ErrorCode::BadParameters, e)],
    };
    let mut kind: Option<RobotKind> = None;
    let mut online: Option<bool> = None;
    for (k, v) in params {
        match k {
            "kind" => match v.parse::<RobotKind>() {
                Ok(x) => kind = Some(x),
                Err(e) => return vec![error_reply(ErrorCode::BadParameters, format!("kind: {e}"))],
            },
            _ => match v {
                "true" => online = Some(true),
                "false" => online = Some(false),
                _ => {
                    return vec![error_reply(
                        ErrorCode::BadParameters,
                        format!("online=`{v}` must be true or false"),
                    )]
                }
            },
        }
    }
    let states = mirror.states(|s| {
        owns(&s.robot)
            && kind.is_none_or(|k| s.kind == k)
            && online.is_none_or(|o| s.online == o)
            && KeyExpr::new(keys::twin_state(&s.robot)).is_ok_and(|k| key_expr.intersects(&k))
    });
    if states.is_empty() && !is_wild(key_expr.as_str()) {
        let robot = keys::parse(key_expr.as_str()).and_then(|k| k.robot());
        return vec![unknown_robot(mirror, robot.unwrap_or_default())];
    }
    states
        .into_iter()
        .filter_map(|s| {
            protocol::encode(&s).ok().map(|payload| ServiceReply::Ok {
                key: keys::twin_state(&s.robot),
                payload,
            })
        })
        .collect()
}

fn is_wild(key: &str) -> bool {
    key.contains('*') || key.contains('$')
}
