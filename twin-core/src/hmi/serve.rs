//! The web HMI's connections: admitted by a [`Front`] (the caps, the accept loop's back-off),
//! TLS when configured (the handshake within the header timeout), HTTP/1 by hyper with the
//! header timeout on every request head (a new connection's first one and a kept-alive
//! connection's next one), each request body read within the idle timeout and at most
//! [`BODY_LIMIT`] ([`LOGIN_BODY_LIMIT`] for the login), the idle timeout on the connection
//! once it becomes a WebSocket (the page's live stream sends ten times a second).

use std::net::SocketAddr;
use std::sync::Arc;

use axum::body::{Body, Bytes};
use axum::extract::ConnectInfo;
use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::Router;
use protocol::ErrorCode;
use tokio::io::{AsyncRead, AsyncWrite};
use tokio_rustls::rustls::ServerConfig;
use tower::ServiceExt;

use super::api::ApiError;
use crate::limits::{Admitted, Front, Guarded, IdleSwitch, ListenerLimits};

/// The largest request body, bytes (below axum's own limit of 2 MiB, which its extractors
/// still apply; a trajectory of a thousand points fits).
pub const BODY_LIMIT: usize = 1 << 20;
/// The largest login body, bytes.
pub const LOGIN_BODY_LIMIT: usize = 64 << 10;

/// Serves `app` on the connections `front` admits until the task is dropped (the connections
/// with it).
pub(super) async fn serve(front: Front, app: Router, tls: Option<Arc<ServerConfig>>) {
    let limits = front.settings();
    let mut conns = tokio::task::JoinSet::new();
    loop {
        tokio::select! {
            c = front.accept() => {
                conns.spawn(connection(c, app.clone(), tls.clone(), limits));
            }
            Some(_) = conns.join_next(), if !conns.is_empty() => {}
        }
    }
}

async fn connection(
    c: Admitted,
    app: Router,
    tls: Option<Arc<ServerConfig>>,
    limits: ListenerLimits,
) {
    let Admitted {
        stream,
        peer,
        permit,
    } = c;
    let switch = IdleSwitch::new(false);
    let io = Guarded::new(stream, limits.idle_timeout, switch.clone());
    match tls {
        None => http(io, peer, app, switch, limits).await,
        Some(config) => {
            let acceptor = tokio_rustls::TlsAcceptor::from(config);
            match tokio::time::timeout(limits.header_timeout, acceptor.accept(io)).await {
                Ok(Ok(tls)) => http(tls, peer, app, switch, limits).await,
                Ok(Err(e)) => tracing::debug!(%peer, "web HMI: TLS handshake failed: {e}"),
                Err(_) => tracing::debug!(%peer, "web HMI: TLS handshake timed out"),
            }
        }
    }
    drop(permit);
}

async fn http<I>(io: I, peer: SocketAddr, app: Router, switch: IdleSwitch, limits: ListenerLimits)
where
    I: AsyncRead + AsyncWrite + Unpin + Send + 'static,
{
    let service =
        hyper::service::service_fn(move |mut req: hyper::Request<hyper::body::Incoming>| {
            req.extensions_mut().insert(ConnectInfo(peer));
            req.extensions_mut().insert(switch.clone());
            let app = app.clone();
            async move { app.oneshot(req.map(Body::new)).await }
        });
    let conn = hyper::server::conn::http1::Builder::new()
        .timer(hyper_util::rt::TokioTimer::new())
        .header_read_timeout(limits.header_timeout)
        .serve_connection(hyper_util::rt::TokioIo::new(io), service)
        .with_upgrades();
    if let Err(e) = conn.await {
        tracing::debug!(%peer, "web HMI connection: {e}");
    }
}

/// Why a body was not read.
enum BodyError {
    TooLarge,
    Failed(axum::Error),
}

async fn read_limited(body: Body, limit: usize) -> Result<Bytes, BodyError> {
    use futures::StreamExt;
    let mut stream = body.into_data_stream();
    let mut buf = Vec::new();
    while let Some(chunk) = stream.next().await {
        let chunk = chunk.map_err(BodyError::Failed)?;
        if buf.len() + chunk.len() > limit {
            return Err(BodyError::TooLarge);
        }
        buf.extend_from_slice(&chunk);
    }
    Ok(Bytes::from(buf))
}

fn too_large(limit: usize) -> Response {
    ApiError::new(
        StatusCode::PAYLOAD_TOO_LARGE,
        ErrorCode::TooLarge,
        format!("the request body is larger than {limit} bytes"),
    )
    .into_response()
}

/// Reads every request's body before its route (within the idle timeout, at most
/// [`BODY_LIMIT`], [`LOGIN_BODY_LIMIT`] for `/api/login`): 413 `too_large`, 408 `timeout` or
/// 400 `bad_request`, as JSON error documents.
pub(super) async fn buffered(
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let limit = if req.uri().path() == "/api/login" {
        LOGIN_BODY_LIMIT
    } else {
        BODY_LIMIT
    };
    let declared = req
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if declared.is_some_and(|n| n > limit as u64) {
        return too_large(limit);
    }
    let wait = crate::limits::plan().settings.idle_timeout;
    let (parts, body) = req.into_parts();
    let bytes = match tokio::time::timeout(wait, read_limited(body, limit)).await {
        Ok(Ok(b)) => b,
        Ok(Err(BodyError::TooLarge)) => return too_large(limit),
        Ok(Err(BodyError::Failed(e))) => {
            return ApiError::new(
                StatusCode::BAD_REQUEST,
                ErrorCode::BadRequest,
                e.to_string(),
            )
            .into_response()
        }
        Err(_) => {
            return ApiError::new(
                StatusCode::REQUEST_TIMEOUT,
                ErrorCode::Timeout,
                format!(
                    "the request body did not arrive within {} s",
                    wait.as_secs()
                ),
            )
            .into_response()
        }
    };
    next.run(axum::extract::Request::from_parts(parts, Body::from(bytes)))
        .await
}

/// A request body as `T`, refusing the fields `T` does not have (by their path, such as
/// `goal.jointz`; `allowed` names top-level ones accepted all the same).
///
/// # Errors
/// The message of a 400: not JSON, not `T`, or the unknown fields.
pub(super) fn strict<T: serde::de::DeserializeOwned>(
    body: &[u8],
    allowed: &[&str],
) -> Result<T, String> {
    let mut unknown = Vec::new();
    let mut de = serde_json::Deserializer::from_slice(body);
    let value: T = serde_ignored::deserialize(&mut de, |path| {
        let p = path.to_string();
        if !allowed.contains(&p.as_str()) {
            unknown.push(p);
        }
    })
    .map_err(|e| e.to_string())?;
    de.end().map_err(|e| e.to_string())?;
    if unknown.is_empty() {
        Ok(value)
    } else {
        let list: Vec<String> = unknown.iter().map(|p| format!("`{p}`")).collect();
        Err(format!(
            "unknown field{} {} (the request has no such field)",
            if unknown.len() == 1 { "" } else { "s" },
            list.join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize, PartialEq)]
    struct Inner {
        a: u32,
    }

    #[derive(Debug, serde::Deserialize, PartialEq)]
    struct Outer {
        inner: Inner,
        #[serde(default)]
        b: Option<u32>,
    }

    #[test]
    fn unknown_fields_are_named_by_their_path() {
        let ok: Outer = strict(br#"{"inner": {"a": 1}}"#, &[]).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(ok.inner.a, 1);
        let e = strict::<Outer>(br#"{"inner": {"a": 1, "z": 2}, "c": 3}"#, &[])
            .err()
            .unwrap_or_default();
        assert!(e.contains("`inner.z`") && e.contains("`c`"), "{e}");
        let ok: Result<Outer, _> = strict(br#"{"inner": {"a": 1}, "schema": "x"}"#, &["schema"]);
        assert!(ok.is_ok());
        assert!(strict::<Outer>(br#"{"inner": {"a": 1}} x"#, &[]).is_err());
    }
}
