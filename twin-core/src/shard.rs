//! The sharded twin (`--shard`): several twin-core instances share the fleet.
//!
//! Each sharded instance declares the liveliness token `twin/@core/<instance>/member` and
//! follows everyone's; the members own the robots by [`protocol::shard::owner`] (rendezvous
//! hashing), which every instance computes alike from the same member set. An instance
//! mirrors, watches (interlocks, diagnosis) and answers for its own robots only:
//!
//! * each instance subscribes to the telemetry keys of its own robots only ([`crate::owned`]), so
//!   the routers forward it only its share; a sample of another member's robot that still
//!   reaches it (around a hand-over) is dropped in the Zenoh callback, by key, before it is
//!   decoded (counted as `dropped_not_owned`), except while an execution of this instance
//!   still follows the robot (a member joined during the motion: the motion is seen through);
//! * a query naming one robot (`twin/<robot>/...`) is answered only by that robot's owner, so
//!   exactly one reply comes back, also the `unknown_robot` error for a robot nobody mirrors
//!   (its would-be owner answers); other members let the query go without a reply;
//! * a wildcard query (`twin/*/state`) reaches every member and each answers for its robots,
//!   so every robot answers once.
//!
//! When a member's token vanishes (it stopped or died; with a killed process, when its
//! session's lease runs out), its robots pass to the remaining members, which subscribe to
//! them (with the agents' cached history, under `--recover`) and mirror them from there;
//! robots that leave a member lose its subscriber and are dropped from its mirror.
//! While the members' views differ (the moment a token comes or goes), a query may see no
//! answer or two for a robot that changes owner.
//!
//! Without `--shard` an instance owns every robot ([`Shard::whole`]).

use std::collections::{BTreeSet, HashSet};
use std::sync::atomic::{AtomicU64, Ordering};

use parking_lot::RwLock;
use protocol::keys;

/// This instance's view of the shard members.
#[derive(Debug)]
pub struct Shard {
    me: String,
    enabled: bool,
    members: RwLock<BTreeSet<String>>,
    dropped: AtomicU64,
    dropped_keys: RwLock<HashSet<String>>,
    changes: AtomicU64,
    subscribed: AtomicU64,
}

impl Shard {
    /// An instance that owns every robot (no `--shard`).
    #[must_use]
    pub fn whole(me: &str) -> Self {
        Self::new(me, false)
    }

    /// A member of a sharded twin; until others are seen it is the only member.
    #[must_use]
    pub fn member(me: &str) -> Self {
        Self::new(me, true)
    }

    fn new(me: &str, enabled: bool) -> Self {
        Self {
            me: me.to_owned(),
            enabled,
            members: RwLock::new(BTreeSet::from([me.to_owned()])),
            dropped: AtomicU64::new(0),
            dropped_keys: RwLock::new(HashSet::new()),
            changes: AtomicU64::new(0),
            subscribed: AtomicU64::new(0),
        }
    }

    /// Whether this instance is a shard member.
    #[must_use]
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Whether this instance owns `robot`.
    #[must_use]
    pub fn owns(&self, robot: &str) -> bool {
        !self.enabled || self.owner(robot).as_deref() == Some(self.me.as_str())
    }

    /// The owner of `robot` in this instance's view.
    #[must_use]
    pub fn owner(&self, robot: &str) -> Option<String> {
        let members = self.members.read();
        protocol::shard::owner(robot, members.iter().map(String::as_str)).map(str::to_owned)
    }

    /// Whether this instance answers a query on `key_expr`: always for wildcards over robots
    /// and for `twin/@core/...`, otherwise when it owns the robot the key names.
    #[must_use]
    pub fn answers(&self, key_expr: &str) -> bool {
        if !self.enabled {
            return true;
        }
        keys::parse(key_expr)
            .and_then(|k| k.robot())
            .is_none_or(|robot| self.owns(robot))
    }

    /// Counts a telemetry sample dropped because another member owns the robot; true the
    /// first time a sample on `key` is dropped.
    pub fn note_dropped(&self, key: &str) -> bool {
        self.dropped.fetch_add(1, Ordering::Relaxed);
        if self.dropped_keys.read().contains(key) {
            return false;
        }
        self.dropped_keys.write().insert(key.to_owned())
    }

    /// Adds or removes a member (its token appeared or vanished); true when the set changed.
    /// This instance never removes itself.
    pub fn set_member(&self, instance: &str, alive: bool) -> bool {
        if !self.enabled || (instance == self.me && !alive) {
            return false;
        }
        let mut members = self.members.write();
        let changed = if alive {
            members.insert(instance.to_owned())
        } else {
            members.remove(instance)
        };
        if changed {
            self.changes.fetch_add(1, Ordering::Relaxed);
        }
        changed
    }

    /// The members, sorted.
    #[must_use]
    pub fn members(&self) -> Vec<String> {
        self.members.read().iter().cloned().collect()
    }

    /// Telemetry samples dropped because another member owns the robot.
    #[must_use]
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }

    /// How often the member set changed.
    #[must_use]
    pub fn changes(&self) -> u64 {
        self.changes.load(Ordering::Relaxed)
    }

    /// Robots this instance holds a telemetry subscriber for.
    #[must_use]
    pub fn subscribed(&self) -> u64 {
        self.subscribed.load(Ordering::Relaxed)
    }

    /// Sets the number of robots with a telemetry subscriber.
    pub fn set_subscribed(&self, robots: usize) {
        self.subscribed.store(robots as u64, Ordering::Relaxed);
    }

    /// Resets the dropped counter (with the mirror's counters).
    pub fn reset_counters(&self) {
        self.dropped.store(0, Ordering::Relaxed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_members_split_and_one_takes_over() {
        let a = Shard::member("twin-a");
        let b = Shard::member("twin-b");
        for s in [&a, &b] {
            s.set_member("twin-a", true);
            s.set_member("twin-b", true);
        }
        let robots: Vec<String> = (0..100).map(|i| format!("r{i}")).collect();
        let (na, nb) = (
            robots.iter().filter(|r| a.owns(r)).count(),
            robots.iter().filter(|r| b.owns(r)).count(),
        );
        assert_eq!(na + nb, 100);
        assert!(na > 30 && nb > 30, "{na} {nb}");
        assert!(robots.iter().all(|r| a.owns(r) != b.owns(r)));
        assert!(a.set_member("twin-b", false));
        assert!(robots.iter().all(|r| a.owns(r)));
        assert!(
            !a.set_member("twin-a", false),
            "an instance never removes itself"
        );
    }

    #[test]
    fn queries_are_answered_by_the_owner_or_by_everyone_for_wildcards() {
        let a = Shard::member("twin-a");
        a.set_member("twin-b", true);
        let mine = (0..50)
            .map(|i| format!("r{i}"))
            .find(|r| a.owns(r))
            .unwrap();
        let theirs = (0..50)
            .map(|i| format!("r{i}"))
            .find(|r| !a.owns(r))
            .unwrap();
        assert!(a.answers(&format!("twin/{mine}/state")));
        assert!(!a.answers(&format!("twin/{theirs}/plan")));
        assert!(a.answers("twin/*/state"));
        assert!(a.answers("twin/**"));
        assert!(a.answers("twin/@core/twin-a/stats"));
        assert!(Shard::whole("x").answers(&format!("twin/{theirs}/plan")));
    }
}
