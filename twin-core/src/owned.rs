//! The sharded twin's telemetry subscriptions: one per robot the instance owns.
//!
//! A `--shard` instance does not subscribe to the whole fleet's telemetry
//! (`fleet/*/telemetry/*`): it declares a subscriber on every telemetry key of every robot it
//! owns, `fleet/<robot>/telemetry/<stream>` (exact keys, one per stream), so the routers
//! forward each instance only its share of the fleet. Exact keys, not
//! `fleet/<robot>/telemetry/*`: a router declares a subscription's key to the routers it
//! propagates it to, and forwards data on a key declared that way by its id; the receiving
//! router then finds the sample's resource and its cached route. On any other key it matches
//! every sample against every resource of its tables, O(fleet) per sample
//! (bench-results/fleet-scale.md: 10x the rate through two routers). The robots are known from their liveliness tokens (`fleet/<robot>/alive`, declared
//! by every agent and bridge), their owners from the member set ([`crate::shard`]). On every
//! change (a robot's token appears, a member comes or goes) and once a second, the
//! subscriptions are brought in line with ownership:
//!
//! * a robot this instance owns and has no subscriber for gets one; a robot handed over from
//!   another member (known at the previous pass and owned by someone else then, or owned by
//!   the members already there when this instance joined) is subscribed with history ([`HANDOVER_HISTORY_S`]): with `--recover`, the agents' caches (`--cache-s`)
//!   give the samples published between the previous owner's last sample and this
//!   subscription;
//! * a robot acquired has its learned state restored from the storage ([`crate::learned`]);
//! * a robot handed over to another member loses its subscriber (unless an execution of this
//!   instance still follows it: the motion is seen through), and the mirror forgets it;
//! * the declarations of one pass go out at once (yielding to the runtime every
//!   [`DECLARE_BATCH`]), not paced: every subscriber declared invalidates the cached routes of
//!   every publisher that can reach it, and the agents then recompute each key's route on its
//!   next sample, so a paced stream of declarations made a 1000-robot agent recompute all its
//!   routes at every step (a hand-over of 500 robots took 18 s in peer mode; at once, the
//!   invalidations land between far fewer samples).
//!
//! A sample of a robot this instance does not own can still reach it for a moment around a
//! hand-over (the subscriber is undeclared after the member set changed); the intake drops
//! it by key and counts it (`dropped_not_owned`), so a steady fleet shows zero there.

use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;
use std::time::Duration;

use meshlink::recovery::{Recovery, TelemetrySubscriber};
use parking_lot::Mutex;
use protocol::keys;
use protocol::messages::telemetry::Stream;
use tokio::sync::Notify;
use zenoh::Session;

use crate::intake::Intake;
use crate::mirror::Mirror;
use crate::shard::Shard;
use crate::taps::Taps;

/// Subscribers declared between two yields to the runtime.
pub const DECLARE_BATCH: usize = 100;

/// How far back a subscriber of a robot acquired after the first pass asks the agents'
/// caches, s: longer than a hand-over takes (the member's token going, then this
/// instance's declarations reaching the agents).
pub const HANDOVER_HISTORY_S: f64 = 3.0;

/// The robots known to exist and what wakes the task that follows ownership.
#[derive(Debug, Default)]
pub struct Owned {
    known: Mutex<BTreeSet<String>>,
    wake: Notify,
}

impl Owned {
    /// A robot's liveliness token was seen.
    pub fn robot_seen(&self, robot: &str) {
        let new = self.known.lock().insert(robot.to_owned());
        if new {
            self.wake.notify_one();
        }
    }

    /// The member set changed.
    pub fn members_changed(&self) {
        self.wake.notify_one();
    }
}

/// What the task that follows ownership works with.
#[derive(Debug)]
pub struct Follow {
    /// The session to declare on.
    pub session: Session,
    /// The recovery of every subscriber (`--recover`).
    pub recover: bool,
    /// Where samples go.
    pub intake: Arc<Intake>,
    /// Who owns what.
    pub shard: Arc<Shard>,
    /// Executions that follow robots.
    pub taps: Arc<Taps>,
    /// The mirror, which forgets robots handed over.
    pub mirror: Arc<Mirror>,
    /// The known robots and the wake-up.
    pub owned: Arc<Owned>,
    /// The learned state: restored for a robot acquired, forgotten for one released.
    pub learned: Arc<crate::learned::Learned>,
}

/// Keeps one telemetry subscriber per owned robot, for ever (the task is aborted when the
/// twin stops).
pub async fn follow(f: Follow) {
    let mut subscribers: HashMap<String, Vec<TelemetrySubscriber>> = HashMap::new();
    // The robots known at the previous pass: one of them acquired now was handed over.
    let mut previous: BTreeSet<String> = BTreeSet::new();
    // Joining members that are there already: the first pass takes robots over from them.
    let mut first_from_others = f.shard.members().len() > 1;
    loop {
        let keep = |r: &str| f.shard.owns(r) || f.taps.watching(r);
        let known: Vec<String> = f.owned.known.lock().iter().cloned().collect();
        let before = subscribers.len();
        subscribers.retain(|robot, _| {
            let kept = keep(robot);
            if !kept {
                f.learned.released(robot);
            }
            kept
        });
        let released = before - subscribers.len();
        let wanted: Vec<&String> = known
            .iter()
            .filter(|r| keep(r) && !subscribers.contains_key(*r))
            .collect();
        let mut acquired = 0;
        for batch in wanted.chunks(DECLARE_BATCH / Stream::COUNT) {
            for robot in batch {
                let handed_over = first_from_others || previous.contains(*robot);
                let recovery = match (f.recover, handed_over) {
                    (false, _) => Recovery::Off,
                    (true, false) => Recovery::Gaps,
                    (true, true) => Recovery::GapsAndHistory {
                        max_age_s: HANDOVER_HISTORY_S,
                    },
                };
                match subscribe(&f.session, robot, recovery, Arc::clone(&f.intake)).await {
                    Ok(s) => {
                        subscribers.insert((*robot).clone(), s);
                        f.learned.taken_on(robot);
                        acquired += 1;
                    }
                    Err(e) => tracing::warn!(robot = %robot, "telemetry subscription: {e}"),
                }
            }
            tokio::task::yield_now().await;
        }
        f.shard.set_subscribed(subscribers.len());
        // A sample taken in while the members changed may have re-added a robot just handed
        // over: the mirror forgets what this instance does not keep.
        let forgotten = f.mirror.retain_robots(keep);
        if acquired + released > 0 || forgotten > 0 {
            tracing::info!(
                members = ?f.shard.members(),
                subscribed = subscribers.len(),
                acquired,
                released,
                forgotten,
                "telemetry subscriptions follow ownership"
            );
        }
        previous = known.into_iter().collect();
        first_from_others = false;
        tokio::select! {
            () = f.owned.wake.notified() => {
                // Let a burst of changes (many tokens at once) settle into one pass.
                tokio::time::sleep(Duration::from_millis(20)).await;
            }
            () = tokio::time::sleep(Duration::from_secs(1)) => {}
        }
    }
}

/// One robot's telemetry subscribers, one per stream, feeding the intake.
async fn subscribe(
    session: &Session,
    robot: &str,
    recovery: Recovery,
    intake: Arc<Intake>,
) -> Result<Vec<TelemetrySubscriber>, meshlink::LinkError> {
    let mut subscribers = Vec::with_capacity(Stream::COUNT);
    for stream in Stream::ALL {
        subscribers.push(
            meshlink::recovery::subscribe_telemetry(
                session,
                &keys::telemetry(robot, stream),
                recovery,
                crate::node::into_intake(Arc::clone(&intake)),
            )
            .await?,
        );
    }
    Ok(subscribers)
}
