//! A stream of twist commands for a control loop (teleoperation, the experiments' trackers).

use meshlink::publish::send_command;
use protocol::messages::command::{CommandHeader, TwistCommand};

use crate::Ctx;

/// A stream of twist commands for a control loop (teleoperation, the experiments' trackers):
/// opening it sends a stop and waits until the robot's command subscriber is reachable (so
/// nothing goes into the void); every command then holds for `timeout_s`, so a loop that dies
/// stops the robot.
#[derive(Debug)]
pub struct TwistStream {
    publisher: meshlink::TypedPublisher<TwistCommand>,
    issuer: &'static str,
    timeout_s: f64,
}

impl TwistStream {
    /// Opens the stream to `robot`.
    pub async fn open(
        ctx: &Ctx,
        robot: &str,
        issuer: &'static str,
        timeout_s: f64,
    ) -> anyhow::Result<Self> {
        let stop = TwistCommand {
            header: CommandHeader::now(issuer),
            linear: 0.0,
            angular: 0.0,
            timeout_s,
        };
        send_command(&ctx.session, robot, &stop.into(), ctx.timeout).await?;
        Ok(Self {
            publisher: meshlink::TypedPublisher::command(&ctx.session, robot).await?,
            issuer,
            timeout_s,
        })
    }

    /// Sends one twist.
    pub async fn send(&self, linear: f64, angular: f64) -> anyhow::Result<()> {
        Ok(self
            .publisher
            .put(&TwistCommand {
                header: CommandHeader::now(self.issuer),
                linear,
                angular,
                timeout_s: self.timeout_s,
            })
            .await?)
    }
}
