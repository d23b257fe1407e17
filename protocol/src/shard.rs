//! Which instance of a sharded twin owns a robot.
//!
//! Sharded twin-core instances (`--shard`) each declare a liveliness token
//! ([`crate::keys::twin_member`]); every instance sees the same set of members and applies the
//! same rule, so they agree on the owner of every robot without talking to each other:
//! rendezvous (highest random weight) hashing. The owner of a robot is the member with the
//! highest [`weight`] for it. When a member leaves, only its robots move (each to the member
//! with the next-highest weight); when one joins, it takes about `1/n` of the fleet and
//! nothing else moves.
//!
//! The weight is FNV-1a over `member`, a `0xff` separator (never in an id) and `robot`, then
//! the `SplitMix64` finaliser: fixed forever, so instances of different builds agree.

/// The rendezvous weight of `robot` on `member`.
#[must_use]
pub fn weight(member: &str, robot: &str) -> u64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    let mut h = OFFSET;
    for b in member
        .bytes()
        .chain(std::iter::once(0xff))
        .chain(robot.bytes())
    {
        h ^= u64::from(b);
        h = h.wrapping_mul(PRIME);
    }
    // `SplitMix64` finaliser: FNV alone leaves the high bits poorly mixed for short ids.
    h ^= h >> 30;
    h = h.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    h ^= h >> 27;
    h = h.wrapping_mul(0x94d0_49bb_1331_11eb);
    h ^ (h >> 31)
}

/// The owner of `robot` among `members` (ties, never seen in practice, go to the greater id);
/// `None` when there are no members.
#[must_use]
pub fn owner<'a, I>(robot: &str, members: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    members.into_iter().max_by_key(|m| (weight(m, robot), *m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids(n: usize) -> Vec<String> {
        (0..n).map(|i| format!("jackal-{i}")).collect()
    }

    #[test]
    fn weight_is_fixed() {
        // The rule is part of the protocol: these values must never change (the same values
        // come out of a ten-line Python transcription of the rule).
        assert_eq!(weight("twin-a", "jackal-1"), 1_640_713_746_150_379_676);
        assert_eq!(weight("twin-b", "jackal-1"), 3_185_876_287_377_180_217);
        assert_ne!(weight("twin-a", "jackal-1"), weight("twin-b", "jackal-1"));
        assert_ne!(weight("ab", "c"), weight("a", "bc"));
    }

    #[test]
    fn every_robot_has_one_owner_and_the_load_is_even() {
        let members = ["twin-a", "twin-b", "twin-c"];
        let mut counts = [0usize; 3];
        for r in ids(3000) {
            let o = owner(&r, members).unwrap();
            counts[members.iter().position(|m| *m == o).unwrap()] += 1;
        }
        for c in counts {
            assert!((850..1150).contains(&c), "uneven shares: {counts:?}");
        }
        assert_eq!(owner("x", std::iter::empty::<&str>()), None);
    }

    #[test]
    fn only_the_leavers_robots_move() {
        let all = ["twin-a", "twin-b", "twin-c"];
        let left = ["twin-a", "twin-c"];
        for r in ids(2000) {
            let before = owner(&r, all).unwrap();
            let after = owner(&r, left).unwrap();
            if before != "twin-b" {
                assert_eq!(before, after, "{r} moved though its owner stayed");
            }
        }
    }

    #[test]
    fn order_of_members_does_not_matter() {
        for r in ids(200) {
            assert_eq!(
                owner(&r, ["twin-a", "twin-b"]),
                owner(&r, ["twin-b", "twin-a"])
            );
        }
    }
}
