//! `twin/@core/<instance>/stats`: the counters of one twin-core instance.
//!
//! Parameter `reset=true` returns the counters and then resets them (benchmarks use it after
//! a warm-up).

use protocol::keys;
use protocol::messages::twin::{ShardStats, TwinStats};
use protocol::ErrorCode;

use super::{encode_reply, error_reply, parse_parameters, ServiceReply};
use crate::intake::Intake;
use crate::mirror::Mirror;
use crate::shard::Shard;

/// Query counters of the node.
#[derive(Debug, Clone, Copy, Default)]
pub struct QueryCounters {
    /// Queries answered.
    pub queries: u64,
    /// Queries answered with an error.
    pub errors: u64,
}

/// Answers a stats query.
#[must_use]
pub fn answer(
    mirror: &Mirror,
    shard: &Shard,
    (intake, learned, ros2): (
        &Intake,
        &crate::learned::Learned,
        &[(&'static str, std::sync::Arc<ros2_gateway::GatewayStats>)],
    ),
    instance: &str,
    parameters: &str,
    q: QueryCounters,
) -> ServiceReply {
    let reset = match parse_parameters(parameters, &["reset"]) {
        Ok(p) => match p.first() {
            None | Some((_, "false")) => false,
            Some((_, "true" | "")) => true,
            Some((_, v)) => {
                return error_reply(
                    ErrorCode::BadParameters,
                    format!("reset=`{v}` must be true or false"),
                )
            }
        },
        Err(e) => return error_reply(ErrorCode::BadParameters, e),
    };
    let s = mirror.summary();
    let shard_stats = shard.enabled().then(|| ShardStats {
        members: shard.members(),
        dropped_not_owned: shard.dropped(),
        member_changes: shard.changes(),
        subscribed_robots: shard.subscribed(),
    });
    let consumers = intake.stats();
    if reset {
        mirror.reset_counters();
        shard.reset_counters();
        intake.reset_counters();
    }
    let doc = TwinStats {
        instance: instance.to_owned(),
        robots: s.robots,
        online: s.online,
        received: s.received,
        lost: s.lost,
        rejected: s.rejected,
        queries: q.queries,
        query_errors: q.errors,
        latency: s.latency,
        shard: shard_stats,
        intake: consumers,
        keys_undeclared: intake.keys_undeclared(),
        ros2: ros2.iter().map(|(n, s)| s.snapshot(n)).collect(),
        learned: learned.stats.counts(),
        admission: s.admission,
    };
    encode_reply(&keys::twin_stats(instance), &doc)
}
