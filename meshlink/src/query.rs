//! Typed queries: `get` a selector, decode every reply and every error reply.

use std::time::Duration;

use protocol::messages::twin::ErrorReply;
use protocol::{DecodeError, Document};
use zenoh::query::{ConsolidationMode, QueryTarget};
use zenoh::Session;

use crate::LinkError;

/// One reply of a typed query.
#[derive(Debug)]
pub enum Reply<T> {
    /// A document of the expected type.
    Doc {
        /// Key of the reply.
        key: String,
        /// The document.
        doc: T,
    },
    /// An error reply of the service.
    Error(ErrorReply),
    /// A reply that could not be decoded.
    Undecodable {
        /// Key of the reply (empty for error replies).
        key: String,
        /// Why.
        error: DecodeError,
    },
}

/// Gets `selector` and returns every reply, unconsolidated (one per replying key and
/// queryable), within `timeout`.
pub async fn get<T: Document>(
    session: &Session,
    selector: &str,
    timeout: Duration,
) -> Result<Vec<Reply<T>>, LinkError> {
    fetch(session, selector, None, timeout).await
}

/// The one `get` of this module: with an optional JSON request payload.
async fn fetch<T: Document>(
    session: &Session,
    selector: &str,
    payload: Option<Vec<u8>>,
    timeout: Duration,
) -> Result<Vec<Reply<T>>, LinkError> {
    let mut get = session
        .get(selector)
        .consolidation(ConsolidationMode::None)
        .target(QueryTarget::All)
        .timeout(timeout);
    if let Some(bytes) = payload {
        get = get
            .payload(bytes)
            .encoding(zenoh::bytes::Encoding::APPLICATION_JSON);
    }
    let replies = get
        .await
        .map_err(|e| LinkError::zenoh(format!("get {selector}"), &e))?;
    let mut out = Vec::new();
    while let Ok(reply) = replies.recv_async().await {
        match reply.result() {
            Ok(sample) => {
                let key = sample.key_expr().as_str().to_owned();
                let bytes = sample.payload().to_bytes();
                out.push(match protocol::decode::<T>(&bytes) {
                    Ok(doc) => Reply::Doc { key, doc },
                    Err(error) => Reply::Undecodable { key, error },
                });
            }
            Err(err) => {
                let bytes = err.payload().to_bytes();
                out.push(match protocol::decode::<ErrorReply>(&bytes) {
                    Ok(e) => Reply::Error(e),
                    Err(error) => Reply::Undecodable {
                        key: String::new(),
                        error,
                    },
                });
            }
        }
    }
    Ok(out)
}

/// Why a single-answer query gave no document.
#[derive(Debug, thiserror::Error)]
pub enum QueryError {
    /// The transport failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// Nobody answered.
    #[error(
        "no reply to `{selector}` within {timeout_ms} ms; is twin-core running and reachable?"
    )]
    NoReply {
        /// The selector.
        selector: String,
        /// The timeout.
        timeout_ms: u128,
    },
    /// The service answered with an error.
    #[error("{}: {}", .0.code, .0.message)]
    Service(ErrorReply),
    /// The reply could not be decoded.
    #[error("reply on `{key}` could not be decoded: {error}")]
    Undecodable {
        /// Key.
        key: String,
        /// Why.
        error: DecodeError,
    },
}

/// Gets `selector` and returns its first document, or the service's error.
pub async fn get_one<T: Document>(
    session: &Session,
    selector: &str,
    timeout: Duration,
) -> Result<T, QueryError> {
    first_doc(
        get::<T>(session, selector, timeout).await?,
        selector,
        timeout,
    )
}

/// Sends `request` as the payload of a get on `selector` (a service call) and returns the
/// first reply document, or the service's error.
pub async fn call<Req: Document, Rep: Document>(
    session: &Session,
    selector: &str,
    request: &Req,
    timeout: Duration,
) -> Result<Rep, QueryError> {
    let bytes = protocol::encode(request).map_err(LinkError::from)?;
    let replies = fetch::<Rep>(session, selector, Some(bytes), timeout).await?;
    first_doc(replies, selector, timeout)
}

/// The first document of `replies`, else the last error, else "no reply".
fn first_doc<T>(
    replies: Vec<Reply<T>>,
    selector: &str,
    timeout: Duration,
) -> Result<T, QueryError> {
    let mut error = None;
    for reply in replies {
        match reply {
            Reply::Doc { doc, .. } => return Ok(doc),
            Reply::Error(e) => error = Some(QueryError::Service(e)),
            Reply::Undecodable { key, error: e } => {
                error = Some(QueryError::Undecodable { key, error: e });
            }
        }
    }
    Err(error.unwrap_or(QueryError::NoReply {
        selector: selector.to_owned(),
        timeout_ms: timeout.as_millis(),
    }))
}

/// Waits until a queryable for `key` is reachable (peers learn about each other by gossip
/// after a session opens; a get sent before that reaches nobody), up to `timeout`.
///
/// # Errors
/// [`LinkError::NoQueryable`] when none appeared in time.
pub async fn wait_matched(
    session: &Session,
    key: &str,
    timeout: Duration,
) -> Result<(), LinkError> {
    let querier = session
        .declare_querier(key.to_owned())
        .await
        .map_err(|e| LinkError::zenoh(format!("declare querier {key}"), &e))?;
    let deadline = tokio::time::Instant::now() + timeout;
    loop {
        let matched = querier
            .matching_status()
            .await
            .map_err(|e| LinkError::zenoh(format!("matching status of {key}"), &e))?
            .matching();
        if matched {
            return Ok(());
        }
        if tokio::time::Instant::now() >= deadline {
            return Err(LinkError::NoQueryable {
                key: key.to_owned(),
                timeout_ms: timeout.as_millis(),
            });
        }
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
}
