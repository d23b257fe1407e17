//! The HMI's gate over HTTP ([`super::auth`] holds the operators, sessions and limits): the
//! middleware that admits every API route, the WebSocket and the meshes, and the login and
//! logout routes.

use std::sync::Arc;

use axum::extract::State;
use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::Json;
use protocol::ErrorCode;
use serde::Deserialize;

use super::api::ApiError;
use super::Shared;

/// The target of the operators' controls and logins in the log (every one written: the log
/// limit of the listeners' lines does not apply to it).
pub const AUDIT: &str = "twin_core::audit";

/// The session cookie of a request, if it has one.
fn session_cookie(headers: &axum::http::HeaderMap) -> Option<&str> {
    headers
        .get(header::COOKIE)
        .and_then(|v| v.to_str().ok())
        .and_then(|c| super::auth::cookie(c, super::auth::COOKIE))
}

/// The operator a request was admitted for (`local` on an open HMI).
#[derive(Debug, Clone)]
pub struct Operator(pub String);

impl Operator {
    /// The issuer of the commands this operator sends: `twin-core/<instance>/hmi/<user>`.
    pub(super) fn issuer(&self, s: &Shared) -> String {
        format!("{}/{}", s.issuer, self.0)
    }
}

/// The client's address (the loopback address when the server did not record one: tests).
fn client_ip(req: &axum::extract::Request) -> std::net::IpAddr {
    req.extensions()
        .get::<axum::extract::ConnectInfo<std::net::SocketAddr>>()
        .map_or(std::net::IpAddr::V4(std::net::Ipv4Addr::LOCALHOST), |c| {
            c.0.ip()
        })
}

fn refused(r: &super::auth::Refusal) -> Response {
    match r {
        super::auth::Refusal::Unauthorized => ApiError::new(
            StatusCode::UNAUTHORIZED,
            ErrorCode::Unauthorized,
            "log in (POST /api/login {\"token\": ..}) or send `Authorization: Bearer <token>`",
        )
        .into_response(),
        super::auth::Refusal::TooMany(wait) => {
            let secs = wait.as_secs().max(1);
            let mut r = ApiError::new(
                StatusCode::TOO_MANY_REQUESTS,
                ErrorCode::TooManyAttempts,
                format!("too many failed attempts from this address: retry in {secs} s"),
            )
            .into_response();
            if let Ok(v) = header::HeaderValue::from_str(&secs.to_string()) {
                r.headers_mut().insert(header::RETRY_AFTER, v);
            }
            r
        }
    }
}

/// Admits a request to the API, the WebSocket and the meshes with an operator's bearer token
/// or session cookie (when operators are configured), and logs every control with its
/// operator.
pub(super) async fn gate(
    State(s): State<Arc<Shared>>,
    mut req: axum::extract::Request,
    next: axum::middleware::Next,
) -> Response {
    let headers = req.headers();
    let bearer = headers
        .get(header::AUTHORIZATION)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.strip_prefix("Bearer "));
    let session = session_cookie(headers);
    match s.gate.admit(client_ip(&req), bearer, session) {
        Ok(user) => {
            if req.method() == axum::http::Method::POST {
                // The audit trail: a target the log limit leaves alone (crate::limits).
                tracing::info!(
                    target: AUDIT,
                    operator = %user,
                    path = %req.uri().path(),
                    "web HMI control"
                );
            }
            req.extensions_mut().insert(Operator(user));
            next.run(req).await
        }
        Err(r) => refused(&r),
    }
}

#[derive(Deserialize)]
struct LoginBody {
    token: String,
}

/// `POST /api/login {"token": ..}`: a session cookie for the operator of the token.
pub(super) async fn login(State(s): State<Arc<Shared>>, req: axum::extract::Request) -> Response {
    let ip = client_ip(&req);
    // The body was read by `serve::buffered` (at most `LOGIN_BODY_LIMIT`, 413 otherwise).
    let body = match axum::body::to_bytes(req.into_body(), super::serve::LOGIN_BODY_LIMIT).await {
        Ok(b) => b,
        Err(e) => {
            return ApiError::new(
                StatusCode::BAD_REQUEST,
                ErrorCode::BadRequest,
                e.to_string(),
            )
            .into_response()
        }
    };
    let b = match super::serve::strict::<LoginBody>(&body, &[]) {
        Ok(b) => b,
        Err(e) => {
            return ApiError::new(
                StatusCode::BAD_REQUEST,
                ErrorCode::BadRequest,
                format!("{e} (expected {{\"token\": \"...\"}})"),
            )
            .into_response()
        }
    };
    if !s.gate.enabled() {
        return Json(serde_json::json!({"user": "local", "auth": false})).into_response();
    }
    match s.gate.login(ip, &b.token) {
        Ok((id, user)) => {
            tracing::info!(target: AUDIT, operator = %user, "web HMI login");
            let cookie = format!(
                "{}={id}; HttpOnly; SameSite=Strict; Path=/; Max-Age={}{}",
                super::auth::COOKIE,
                super::auth::SESSION_IDLE.as_secs(),
                if s.secure { "; Secure" } else { "" }
            );
            (
                [(header::SET_COOKIE, cookie)],
                Json(serde_json::json!({"user": user, "auth": true})),
            )
                .into_response()
        }
        Err(super::auth::Refusal::Unauthorized) => {
            tracing::warn!(from = %ip, "web HMI: failed login");
            ApiError::new(
                StatusCode::UNAUTHORIZED,
                ErrorCode::Unauthorized,
                "that token is not one of this twin's operators",
            )
            .into_response()
        }
        Err(r) => refused(&r),
    }
}

/// `POST /api/logout`: ends the session of the cookie.
pub(super) async fn logout(
    State(s): State<Arc<Shared>>,
    headers: axum::http::HeaderMap,
) -> Response {
    if let Some(id) = session_cookie(&headers) {
        s.gate.logout(id);
    }
    let expired = format!(
        "{}=; HttpOnly; SameSite=Strict; Path=/; Max-Age=0",
        super::auth::COOKIE
    );
    ([(header::SET_COOKIE, expired)], StatusCode::NO_CONTENT).into_response()
}
