//! twinctl's exit codes, for scripts: what went wrong, from the error's chain.
//!
//! | code | meaning |
//! |---|---|
//! | 0 | done |
//! | 1 | any other failure (a file that cannot be read, a bad reply, ...) |
//! | 2 | usage: a bad flag or value (clap), or a bad Zenoh configuration |
//! | 3 | unreachable: no session to the mesh, no reply from the twin, nobody subscribed to a command |
//! | 4 | refused: the twin or the robot said no (a service's error reply, a failed rehearsal, a rejected or aborted motion) |
//! | 5 | timeout: the twin or the robot answered too late (a service's `timeout`, a motion that did not finish in time) |

use meshlink::query::QueryError;
use meshlink::LinkError;
use protocol::ErrorCode;

/// Exit code of a usage error.
pub const USAGE: u8 = 2;
/// Exit code of an unreachable twin or robot.
pub const UNREACHABLE: u8 = 3;
/// Exit code of a refusal by the twin or the robot.
pub const REFUSED: u8 = 4;
/// Exit code of a timeout.
pub const TIMEOUT: u8 = 5;

/// The text `twinctl --help` ends with.
pub const HELP: &str = "Exit codes: 0 done; 1 other failure; 2 usage (a bad flag, value or Zenoh configuration); \
3 unreachable (no session, no reply from the twin, the robot offline or nobody subscribed to a command); \
4 refused by the twin or the robot (an error reply, a failed rehearsal, a rejected or aborted motion); \
5 timeout (the twin's `timeout`, a motion that did not finish in time).";

/// The robot or the twin refused (or aborted) what was asked.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct Refused(pub String);

/// The robot cannot be reached: nothing was sent.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct Unreachable(pub String);

/// The robot or the twin did not finish in time.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct TimedOut(pub String);

/// The exit code of `e`: the first cause in its chain that says what happened.
#[must_use]
pub fn code(e: &anyhow::Error) -> u8 {
    for cause in e.chain() {
        if cause.is::<Refused>() {
            return REFUSED;
        }
        if cause.is::<TimedOut>() {
            return TIMEOUT;
        }
        if cause.is::<Unreachable>() {
            return UNREACHABLE;
        }
        if let Some(q) = cause.downcast_ref::<QueryError>() {
            return match q {
                QueryError::NoReply { .. } => UNREACHABLE,
                QueryError::Service(r) if r.code == ErrorCode::Timeout => TIMEOUT,
                QueryError::Service(r) if r.code == ErrorCode::BadRequest => USAGE,
                QueryError::Service(_) => REFUSED,
                QueryError::Link(l) => link(l),
                QueryError::Undecodable { .. } => 1,
            };
        }
        if let Some(l) = cause.downcast_ref::<LinkError>() {
            return link(l);
        }
    }
    1
}

fn link(l: &LinkError) -> u8 {
    match l {
        LinkError::Config(_) => USAGE,
        LinkError::Zenoh { .. } | LinkError::Unmatched { .. } | LinkError::NoQueryable { .. } => {
            UNREACHABLE
        }
        LinkError::Encode(_) => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::messages::twin::ErrorReply;

    #[test]
    fn each_kind_of_failure_has_its_code() {
        let service = |code| {
            anyhow::Error::from(QueryError::Service(ErrorReply {
                code,
                message: "m".into(),
            }))
            .context("executing on `r`")
        };
        assert_eq!(code(&service(ErrorCode::RehearsalFailed)), REFUSED);
        assert_eq!(code(&service(ErrorCode::Timeout)), TIMEOUT);
        assert_eq!(code(&service(ErrorCode::BadRequest)), USAGE);
        let no_reply = anyhow::Error::from(QueryError::NoReply {
            selector: "twin/r/state".into(),
            timeout_ms: 2000,
        });
        assert_eq!(code(&no_reply), UNREACHABLE);
        assert_eq!(
            code(&anyhow::Error::from(LinkError::Config("x".into())).context("opening")),
            USAGE
        );
        assert_eq!(
            code(&anyhow::Error::from(Refused("aborted".into()))),
            REFUSED
        );
        assert_eq!(code(&anyhow::Error::from(TimedOut("late".into()))), TIMEOUT);
        assert_eq!(code(&anyhow::anyhow!("something else")), 1);
    }
}
