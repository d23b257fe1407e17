//! The raw baseline: a plain Zenoh subscriber that records one-way latency from the
//! publisher's stamp (an 8-byte attachment) to its callback, and serves its histogram.

use std::sync::Arc;

use anyhow::Context;
use hdrhistogram::Histogram;
use meshlink::ZenohArgs;
use std::sync::Mutex;

use protocol::keys::{BENCH_RAW as RAW_KEY, BENCH_SINK_STATS as STATS_KEY};
use protocol::messages::twin::LatencySummary;

/// `twinctl bench sink`
#[derive(Debug, clap::Args)]
pub struct SinkArgs {}

fn new_hist() -> Histogram<u64> {
    Histogram::new_with_bounds(1, 60_000_000, 3).unwrap_or_else(|_| unreachable!("valid bounds"))
}

pub async fn run(_args: &SinkArgs, zenoh: &ZenohArgs) -> anyhow::Result<()> {
    let session = meshlink::open_session(zenoh).await?;
    let hist = Arc::new(Mutex::new(new_hist()));
    let h = Arc::clone(&hist);
    let _sub = session
        .declare_subscriber(RAW_KEY)
        .callback(move |sample| {
            let now = protocol::time::now_ns();
            if let Some(a) = sample.attachment() {
                let b = a.to_bytes();
                if let Ok(arr) = <[u8; 8]>::try_from(&b[..]) {
                    let stamp = u64::from_le_bytes(arr);
                    if let Ok(mut h) = h.lock() {
                        h.saturating_record((now.saturating_sub(stamp) / 1000).max(1));
                    }
                }
            }
        })
        .await
        .map_err(|e| anyhow::anyhow!("subscribing to {RAW_KEY}: {e}"))?;
    let q = session
        .declare_queryable(STATS_KEY)
        .await
        .map_err(|e| anyhow::anyhow!("declaring {STATS_KEY}: {e}"))?;
    while let Ok(query) = q.recv_async().await {
        let doc = {
            let mut h = hist.lock().map_err(|_| anyhow::anyhow!("poisoned"))?;
            let doc = LatencySummary {
                count: h.len(),
                p50_ms: h.value_at_quantile(0.5) as f64 / 1000.0,
                p99_ms: h.value_at_quantile(0.99) as f64 / 1000.0,
                max_ms: h.max() as f64 / 1000.0,
            };
            if query.parameters().as_str().contains("reset=true") {
                h.reset();
            }
            doc
        };
        query
            .reply(STATS_KEY, protocol::encode(&doc)?)
            .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
            .await
            .map_err(|e| anyhow::anyhow!("{e}"))
            .context("replying")?;
    }
    Ok(())
}
