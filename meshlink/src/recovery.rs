//! Telemetry subscribers that recover what a partition made them miss.
//!
//! zenoh-ext's advanced subscriber detects a sequence gap of a cached publisher and asks the
//! publisher's cache for the missing samples at once. Right after a link comes back that query
//! can find no route: a reconnecting Zenoh client sends its data before its declarations have
//! left (`zenoh::net::routing::gateway::new_transport_unicast` releases its tables lock, then
//! sends the declarations; a client routes data to its router while the subscriber interest is
//! not finalized), so the first sample after the gap may reach us before the publisher's cache
//! queryable does. The query then ends empty and zenoh-ext reports the gap as missed.
//!
//! [`subscribe_telemetry`] adds a second chance: every miss zenoh-ext reports is asked for
//! again from the same cache after [`RETRY_DELAYS_MS`], and what arrives is handed over as
//! [`Arrival::Late`] (older than samples already delivered: a mirror keeps its newer state, a
//! recorder records it).

use std::collections::{BTreeSet, HashMap};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use zenoh::sample::Sample;
use zenoh::session::EntityGlobalId;
use zenoh::Session;

use crate::LinkError;

/// How a sample reached a [`TelemetrySubscriber`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arrival {
    /// In order: live, or recovered by zenoh-ext before the samples that followed it.
    InOrder,
    /// Recovered after newer samples from the same publisher were delivered.
    Late,
}

/// Delays (after the miss was reported) of the repeated queries for missed samples.
pub const RETRY_DELAYS_MS: [u64; 5] = [200, 500, 1000, 2000, 4000];

/// A telemetry subscriber: plain, or (with `recover`) zenoh-ext's advanced subscriber that
/// detects sequence gaps of cached publishers and fetches the missed samples from their
/// caches (after a partition, the samples published during the cut arrive, in order), with
/// late retries of what it reported missed.
#[derive(Debug)]
pub enum TelemetrySubscriber {
    /// Plain.
    Plain(zenoh::pubsub::Subscriber<()>),
    /// Recovering.
    Recovering {
        /// zenoh-ext's subscriber (its miss listener runs in the background).
        subscriber: zenoh_ext::AdvancedSubscriber<()>,
        /// The task asking the caches again for reported misses.
        retries: AbortOnDrop,
    },
}

/// A task aborted when dropped.
#[derive(Debug)]
pub struct AbortOnDrop(tokio::task::JoinHandle<()>);

impl Drop for AbortOnDrop {
    fn drop(&mut self) {
        self.0.abort();
    }
}

/// A gap zenoh-ext gave up on: sequence numbers `first..=last` of `source`.
#[derive(Debug, Clone, Copy)]
struct Gap {
    source: EntityGlobalId,
    first: u32,
    last: u32,
}

/// What a [`TelemetrySubscriber`] recovers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Recovery {
    /// Nothing: a plain subscriber.
    Off,
    /// The gaps of cached publishers (zenoh-ext's recovery, with late retries).
    Gaps,
    /// The gaps, and at declaration the samples of the last `max_age_s` seconds from every
    /// cached publisher (a robot handed over to this subscriber: what was published between
    /// its previous subscriber's last sample and this one), handed over as [`Arrival::Late`]:
    /// older than the live samples already delivered. (Not zenoh-ext's own history: in
    /// zenoh-ext 1.10.2 a heartbeat arriving while its history query runs makes it deliver
    /// the first live sample before the history, and then drop the history as duplicates.)
    GapsAndHistory {
        /// How far back, s.
        max_age_s: f64,
    },
}

impl From<bool> for Recovery {
    fn from(recover: bool) -> Self {
        if recover {
            Self::Gaps
        } else {
            Self::Off
        }
    }
}

/// Declares a subscriber on `key` calling `callback` for every sample (see
/// [`TelemetrySubscriber`]).
pub async fn subscribe_telemetry(
    session: &Session,
    key: &str,
    recovery: impl Into<Recovery>,
    callback: impl Fn(Sample, Arrival) + Send + Sync + 'static,
) -> Result<TelemetrySubscriber, LinkError> {
    use zenoh_ext::AdvancedSubscriberBuilderExt;
    let op = || format!("declare subscriber {key}");
    let recovery = recovery.into();
    if recovery == Recovery::Off {
        let subscriber = session
            .declare_subscriber(key.to_owned())
            .callback(move |s| callback(s, Arrival::InOrder))
            .await
            .map_err(|e| LinkError::zenoh(op(), &e))?;
        return Ok(TelemetrySubscriber::Plain(subscriber));
    }
    let callback = Arc::new(callback);
    // The first and the last sequence number delivered per publisher: a miss report follows
    // the last directly; history is what came before the first.
    let seen: Arc<Mutex<HashMap<EntityGlobalId, (u32, u32)>>> = Arc::default();
    let (live_cb, live_seen, last_sn) =
        (Arc::clone(&callback), Arc::clone(&seen), Arc::clone(&seen));
    let subscriber = session
        .declare_subscriber(key.to_owned())
        .callback(move |s: Sample| {
            if let Some(info) = s.source_info() {
                if let Ok(mut map) = live_seen.lock() {
                    let sn = info.source_sn();
                    map.entry(*info.source_id())
                        .and_modify(|e| e.1 = sn)
                        .or_insert((sn, sn));
                }
            }
            live_cb(s, Arrival::InOrder);
        })
        .recovery(zenoh_ext::RecoveryConfig::default().heartbeat())
        .await
        .map_err(|e| LinkError::zenoh(op(), &e))?;
    let (tx, rx) = tokio::sync::mpsc::unbounded_channel::<Gap>();
    subscriber
        .sample_miss_listener()
        .callback(move |miss: zenoh_ext::Miss| {
            // zenoh-ext calls this under its own lock, before the sample after the gap.
            let last = last_sn
                .lock()
                .ok()
                .and_then(|m| m.get(&miss.source()).map(|e| e.1));
            if let (Some(last), true) = (last, miss.nb() > 0) {
                let _ = tx.send(Gap {
                    source: miss.source(),
                    first: last.wrapping_add(1),
                    last: last.wrapping_add(miss.nb()),
                });
            }
        })
        .background()
        .await
        .map_err(|e| LinkError::zenoh(format!("declare miss listener {key}"), &e))?;
    let late = move |s| callback(s, Arrival::Late);
    let (session, key) = (session.clone(), key.to_owned());
    let retries = AbortOnDrop(tokio::spawn(async move {
        if let Recovery::GapsAndHistory { max_age_s } = recovery {
            fetch_history(&session, &key, max_age_s, &seen, &late).await;
        }
        serve_gaps(session, key, rx, late).await;
    }));
    Ok(TelemetrySubscriber::Recovering {
        subscriber,
        retries,
    })
}

/// Asks every cached publisher of `key` for its samples of the last `max_age_s` seconds and
/// delivers those older than the first live sample of their publisher, in order (once the
/// first live samples are in, up to 1 s, so the cut between history and live is known).
async fn fetch_history(
    session: &Session,
    key: &str,
    max_age_s: f64,
    seen: &Mutex<HashMap<EntityGlobalId, (u32, u32)>>,
    deliver: &impl Fn(Sample),
) {
    let selector = format!("{key}/@adv/**?_time=[now(-{max_age_s}s)..]");
    let replies = match session
        .get(&selector)
        .consolidation(zenoh::query::ConsolidationMode::None)
        .accept_replies(zenoh::query::ReplyKeyExpr::Any)
        .timeout(Duration::from_secs(5))
        .await
    {
        Ok(r) => r,
        Err(e) => {
            tracing::warn!("{key}: history query: {e}");
            return;
        }
    };
    let mut history = Vec::new();
    while let Ok(reply) = replies.recv_async().await {
        if let Ok(sample) = reply.into_result() {
            if let Some(info) = sample.source_info() {
                history.push((*info.source_id(), info.source_sn(), sample));
            }
        }
    }
    let deadline = tokio::time::Instant::now() + Duration::from_secs(1);
    let sources: std::collections::HashSet<EntityGlobalId> = history.iter().map(|h| h.0).collect();
    while tokio::time::Instant::now() < deadline
        && !seen
            .lock()
            .is_ok_and(|m| sources.iter().all(|s| m.contains_key(s)))
    {
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    let first: HashMap<EntityGlobalId, u32> = seen
        .lock()
        .map(|m| m.iter().map(|(k, v)| (*k, v.0)).collect())
        .unwrap_or_default();
    history.sort_by_key(|h| h.1);
    let mut delivered = 0usize;
    for (source, sn, sample) in history {
        if first.get(&source).is_none_or(|f| sn < *f) {
            deliver(sample);
            delivered += 1;
        }
    }
    tracing::debug!("{key}: {delivered} samples of the last {max_age_s} s from the caches");
}

/// Asks the caches again for every reported gap, each in its own task.
async fn serve_gaps(
    session: Session,
    key: String,
    mut gaps: tokio::sync::mpsc::UnboundedReceiver<Gap>,
    deliver: impl Fn(Sample) + Send + Sync + 'static,
) {
    let deliver = Arc::new(deliver);
    let mut tasks = tokio::task::JoinSet::new();
    while let Some(gap) = gaps.recv().await {
        while tasks.try_join_next().is_some() {}
        tasks.spawn(retry_gap(
            session.clone(),
            key.clone(),
            gap,
            Arc::clone(&deliver),
        ));
    }
}

/// Queries the publisher's cache for `gap` at each of [`RETRY_DELAYS_MS`] until every sample
/// of it came back; logs what stayed lost.
async fn retry_gap(
    session: Session,
    key: String,
    gap: Gap,
    deliver: Arc<impl Fn(Sample) + Send + Sync + 'static>,
) {
    let wanted = u64::from(gap.last.wrapping_sub(gap.first)) + 1;
    let mut got = BTreeSet::new();
    let query_key = format!("{key}/@adv/*/{}/{}/**", gap.source.zid(), gap.source.eid());
    let start = tokio::time::Instant::now();
    for delay in RETRY_DELAYS_MS {
        tokio::time::sleep_until(start + Duration::from_millis(delay)).await;
        let replies = session
            .get(format!("{query_key}?_sn={}..{}", gap.first, gap.last))
            .consolidation(zenoh::query::ConsolidationMode::None)
            .accept_replies(zenoh::query::ReplyKeyExpr::Any)
            .timeout(Duration::from_secs(5))
            .await;
        let Ok(replies) = replies else { continue };
        while let Ok(reply) = replies.recv_async().await {
            let Ok(sample) = reply.into_result() else {
                continue;
            };
            let Some(sn) = sample
                .source_info()
                .filter(|i| *i.source_id() == gap.source)
                .map(zenoh::sample::SourceInfo::source_sn)
            else {
                continue;
            };
            if sn.wrapping_sub(gap.first) <= gap.last.wrapping_sub(gap.first) && got.insert(sn) {
                deliver(sample);
            }
        }
        if got.len() as u64 == wanted {
            tracing::info!(
                "{key}: recovered all {wanted} samples zenoh-ext reported missed from {:?}",
                gap.source
            );
            return;
        }
    }
    tracing::warn!(
        "{key}: {} of {wanted} samples from {:?} stay lost (seq {}..={}; the publisher's cache no longer has them or is unreachable)",
        wanted - got.len() as u64,
        gap.source,
        gap.first,
        gap.last
    );
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use zenoh::sample::SourceInfo;
    use zenoh::Wait;

    fn config(port: u16, listen: bool) -> zenoh::Config {
        let mut c = zenoh::Config::default();
        c.insert_json5("scouting/multicast/enabled", "false")
            .unwrap();
        c.insert_json5("timestamping/enabled", "true").unwrap();
        let ep = format!("[\"tcp/127.0.0.1:{port}\"]");
        let key = if listen {
            "listen/endpoints"
        } else {
            "connect/endpoints"
        };
        c.insert_json5(key, &ep).unwrap();
        c
    }

    /// The race of a reconnection, staged: the publisher's cache answers zenoh-ext's
    /// immediate gap query with nothing (as when its queryable is not yet routed), so zenoh-ext
    /// reports the gap missed; the retry asks again and the samples arrive late, once each.
    #[tokio::test(flavor = "multi_thread")]
    async fn a_gap_the_first_query_misses_is_recovered_late() {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let subscriber_session = zenoh::open(config(port, true)).await.unwrap();
        let publisher_session = zenoh::open(config(port, false)).await.unwrap();
        let publisher = publisher_session
            .declare_publisher("test/recovery")
            .await
            .unwrap();
        let id = publisher.id();
        // The stand-in for the publisher's cache: empty for the first query, then whole.
        let queries = Arc::new(AtomicUsize::new(0));
        let ranges = Arc::new(Mutex::new(Vec::new()));
        let (q, r) = (Arc::clone(&queries), Arc::clone(&ranges));
        let _cache = publisher_session
            .declare_queryable(format!(
                "test/recovery/@adv/pub/{}/{}/**",
                id.zid(),
                id.eid()
            ))
            .callback(move |query| {
                let n = q.fetch_add(1, Ordering::SeqCst);
                let range = query.parameters().get("_sn").unwrap_or("").to_owned();
                r.lock().unwrap().push(range);
                if n == 0 {
                    return;
                }
                for sn in 3..=9u32 {
                    query
                        .reply("test/recovery", sn.to_string())
                        .source_info(SourceInfo::new(id, sn))
                        .wait()
                        .unwrap();
                }
            })
            .await
            .unwrap();
        let got = Arc::new(Mutex::new(Vec::new()));
        let g = Arc::clone(&got);
        let _sub = subscribe_telemetry(&subscriber_session, "test/recovery", true, move |s, a| {
            let sn: u32 = s.payload().try_to_string().unwrap().parse().unwrap();
            g.lock().unwrap().push((sn, a));
        })
        .await
        .unwrap();
        tokio::time::sleep(Duration::from_millis(500)).await;
        for sn in [1u32, 2, 10, 11] {
            publisher
                .put(sn.to_string())
                .source_info(SourceInfo::new(id, sn))
                .await
                .unwrap();
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        let deadline = tokio::time::Instant::now() + Duration::from_secs(10);
        while got.lock().unwrap().len() < 11 && tokio::time::Instant::now() < deadline {
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let got = got.lock().unwrap().clone();
        let in_order: Vec<u32> = got
            .iter()
            .filter(|(_, a)| *a == Arrival::InOrder)
            .map(|(sn, _)| *sn)
            .collect();
        let mut late: Vec<u32> = got
            .iter()
            .filter(|(_, a)| *a == Arrival::Late)
            .map(|(sn, _)| *sn)
            .collect();
        late.sort_unstable();
        assert_eq!(in_order, [1, 2, 10, 11], "{got:?}");
        assert_eq!(late, (3..=9).collect::<Vec<_>>(), "{got:?}");
        let ranges = ranges.lock().unwrap().clone();
        assert_eq!(
            ranges.get(1).map(String::as_str),
            Some("3..9"),
            "{ranges:?}"
        );
    }
}
