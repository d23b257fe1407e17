//! Who may use the web HMI.
//!
//! The operators are named with their tokens in a file (`--http-users <file>`: one
//! `<user> <token>` per line, `#` comments; tokens of 16 characters or more), or one token in
//! the environment (`TWINMESH_HTTP_TOKEN`: user `operator`). With operators configured every
//! API route, the WebSocket and the meshes ask for one of them: a bearer header
//! (`Authorization: Bearer <token>`, for scripts) or the session cookie that
//! `POST /api/login {"token": ..}` sets (`HttpOnly`, `SameSite=Strict`; for the page). The page
//! itself (HTML, scripts) is served to anyone: it holds no data. Tokens are compared in
//! constant time (their SHA-256 digests); a client address with [`MAX_FAILURES`] wrong tokens
//! within [`FAILURE_WINDOW`] has its further wrong tokens (and requests without any) refused
//! with 429 until the window has passed, while a valid token or session still passes (the
//! e-stop is never locked out by someone else's guesses). Without operators the HMI is open,
//! which twin-core allows only on a loopback address.
//!
//! Commands sent through the HMI carry the operator in their issuer
//! (`twin-core/<instance>/hmi/<user>`, recorded with the command), and every control request
//! is logged with the operator.

use std::collections::HashMap;
use std::net::IpAddr;
use std::path::Path;
use std::time::{Duration, Instant};

use parking_lot::Mutex;
use sha2::{Digest, Sha256};
use subtle::ConstantTimeEq;

/// Failed attempts from one address before it is refused for a while.
pub const MAX_FAILURES: u32 = 5;
/// The window of [`MAX_FAILURES`].
pub const FAILURE_WINDOW: Duration = Duration::from_secs(60);
/// Shortest token accepted.
pub const MIN_TOKEN_LEN: usize = 16;
/// The environment variable of a single operator's token.
pub const TOKEN_ENV: &str = "TWINMESH_HTTP_TOKEN";
/// The session cookie.
pub const COOKIE: &str = "twinmesh_session";
/// How long a session lasts without being used.
pub const SESSION_IDLE: Duration = Duration::from_secs(12 * 3600);

/// Why the operators could not be taken from a users file or the token variable.
#[derive(Debug, thiserror::Error)]
pub enum UsersError {
    /// [`TOKEN_ENV`]'s token is too short.
    #[error(
        "{}: the token must have at least {} characters",
        TOKEN_ENV,
        MIN_TOKEN_LEN
    )]
    ShortEnvToken,
    /// The users file cannot be read.
    #[error("--http-users {}: {error}", path.display())]
    Unreadable {
        /// The file.
        path: std::path::PathBuf,
        /// Why.
        error: std::io::Error,
    },
    /// A line of the users file is wrong.
    #[error("--http-users {}: {error}", path.display())]
    File {
        /// The file.
        path: std::path::PathBuf,
        /// What is wrong in it.
        error: Box<UsersError>,
    },
    /// A line is not `<user> <token>`.
    #[error("line {line}: expected `<user> <token>`")]
    NotUserAndToken {
        /// Line number, from 1.
        line: usize,
    },
    /// A user name with other characters.
    #[error("line {line}: user `{user}`: use ASCII letters, digits, `-` and `_`")]
    BadName {
        /// Line number, from 1.
        line: usize,
        /// The name.
        user: String,
    },
    /// A token shorter than [`MIN_TOKEN_LEN`].
    #[error(
        "line {line}: the token of `{user}` must have at least {} characters",
        MIN_TOKEN_LEN
    )]
    ShortToken {
        /// Line number, from 1.
        line: usize,
        /// Whose.
        user: String,
    },
    /// A user named twice.
    #[error("line {line}: user `{user}` given twice")]
    Twice {
        /// Line number, from 1.
        line: usize,
        /// The name.
        user: String,
    },
    /// No user at all.
    #[error("no `<user> <token>` line")]
    Empty,
}

/// The operators and their tokens (digests).
#[derive(Clone)]
pub struct Users {
    users: Vec<(String, [u8; 32])>,
}

impl std::fmt::Debug for Users {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.users.iter().map(|u| u.0.as_str()).collect();
        f.debug_struct("Users").field("names", &names).finish()
    }
}

fn digest(token: &[u8]) -> [u8; 32] {
    Sha256::digest(token).into()
}

impl Users {
    /// One operator, `operator`, with `token`.
    ///
    /// # Errors
    /// The token is shorter than [`MIN_TOKEN_LEN`].
    pub fn single(token: &str) -> Result<Self, UsersError> {
        let token = token.trim();
        if token.len() < MIN_TOKEN_LEN {
            return Err(UsersError::ShortEnvToken);
        }
        Ok(Self {
            users: vec![("operator".into(), digest(token.as_bytes()))],
        })
    }

    /// The operators of a users file (`<user> <token>` per line).
    ///
    /// # Errors
    /// The file cannot be read, or a line (named by number) is not a valid user and token.
    pub fn from_file(path: &Path) -> Result<Self, UsersError> {
        let text = std::fs::read_to_string(path).map_err(|error| UsersError::Unreadable {
            path: path.to_owned(),
            error,
        })?;
        Self::parse(&text).map_err(|e| UsersError::File {
            path: path.to_owned(),
            error: Box::new(e),
        })
    }

    /// The operators of a users file's text.
    ///
    /// # Errors
    /// A line (named by number) is not `<user> <token>`, a user is named twice, or there is
    /// no user.
    pub fn parse(text: &str) -> Result<Self, UsersError> {
        let mut users = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let mut parts = line.split_whitespace();
            let (Some(user), Some(token), None) = (parts.next(), parts.next(), parts.next()) else {
                return Err(UsersError::NotUserAndToken { line: n + 1 });
            };
            if !user
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
            {
                return Err(UsersError::BadName {
                    line: n + 1,
                    user: user.to_owned(),
                });
            }
            if token.len() < MIN_TOKEN_LEN {
                return Err(UsersError::ShortToken {
                    line: n + 1,
                    user: user.to_owned(),
                });
            }
            if users.iter().any(|(u, _)| u == user) {
                return Err(UsersError::Twice {
                    line: n + 1,
                    user: user.to_owned(),
                });
            }
            users.push((user.to_owned(), digest(token.as_bytes())));
        }
        if users.is_empty() {
            return Err(UsersError::Empty);
        }
        Ok(Self { users })
    }

    /// The operator whose token this is (every token compared, in constant time).
    #[must_use]
    pub fn check(&self, token: &str) -> Option<&str> {
        let d = digest(token.as_bytes());
        let mut found = None;
        for (user, want) in &self.users {
            if bool::from(want.ct_eq(&d)) {
                found = Some(user.as_str());
            }
        }
        found
    }
}

/// Why a request is refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Refusal {
    /// No valid token or session (401).
    Unauthorized,
    /// Too many failures from this address (429), retry after this long.
    TooMany(Duration),
}

/// The HMI's gate: operators, sessions and the failures per address.
#[derive(Debug, Default)]
pub struct Gate {
    users: Option<Users>,
    sessions: Mutex<HashMap<String, (String, Instant)>>,
    failures: Mutex<HashMap<IpAddr, (u32, Instant)>>,
}

impl Gate {
    /// A gate for `users` (`None`: open).
    #[must_use]
    pub fn new(users: Option<Users>) -> Self {
        Self {
            users,
            ..Self::default()
        }
    }

    /// True when operators are configured.
    #[must_use]
    pub fn enabled(&self) -> bool {
        self.users.is_some()
    }

    /// Refuses an address over its failure budget.
    fn throttled(&self, from: IpAddr) -> Option<Duration> {
        let mut f = self.failures.lock();
        match f.get(&from) {
            Some((n, since)) if since.elapsed() < FAILURE_WINDOW => {
                (*n >= MAX_FAILURES).then(|| FAILURE_WINDOW.saturating_sub(since.elapsed()))
            }
            Some(_) => {
                f.remove(&from);
                None
            }
            None => None,
        }
    }

    fn failed(&self, from: IpAddr) {
        let mut f = self.failures.lock();
        let e = f.entry(from).or_insert((0, Instant::now()));
        if e.1.elapsed() >= FAILURE_WINDOW {
            *e = (0, Instant::now());
        }
        e.0 += 1;
        // Bounded: forget the oldest addresses under a flood of them.
        if f.len() > 10_000 {
            f.retain(|_, (_, since)| since.elapsed() < FAILURE_WINDOW);
        }
    }

    /// The operator of a request with this bearer token or session cookie, from `from`.
    ///
    /// # Errors
    /// [`Refusal`]: no valid credential, or too many failures from `from`.
    pub fn admit(
        &self,
        from: IpAddr,
        bearer: Option<&str>,
        session: Option<&str>,
    ) -> Result<String, Refusal> {
        let Some(users) = &self.users else {
            return Ok("local".into());
        };
        // A valid credential always passes, from a throttled address too: the e-stop routes
        // answer an operator whatever others tried from the same address (a NAT, a shared
        // console). Tokens of `MIN_TOKEN_LEN` characters or more are what resists guessing;
        // the limit keeps wrong ones from being answered as anything but 429.
        if let Some(token) = bearer {
            if let Some(user) = users.check(token) {
                return Ok(user.to_owned());
            }
            if let Some(wait) = self.throttled(from) {
                return Err(Refusal::TooMany(wait));
            }
            // Only a wrong token counts against the address (guessing); a missing or expired
            // session (a page opened before a restart) is just refused.
            self.failed(from);
            return Err(Refusal::Unauthorized);
        }
        if let Some(id) = session {
            let mut sessions = self.sessions.lock();
            if let Some((user, used)) = sessions.get_mut(id) {
                if used.elapsed() < SESSION_IDLE {
                    *used = Instant::now();
                    return Ok(user.clone());
                }
                sessions.remove(id);
            }
        }
        match self.throttled(from) {
            Some(wait) => Err(Refusal::TooMany(wait)),
            None => Err(Refusal::Unauthorized),
        }
    }

    /// Logs an operator in with `token`: the new session's id and the operator.
    ///
    /// # Errors
    /// [`Refusal`]: a wrong token, or too many failures from `from`.
    pub fn login(&self, from: IpAddr, token: &str) -> Result<(String, String), Refusal> {
        let user = self.admit(from, Some(token), None)?;
        let id: String = {
            use rand::Rng;
            let bytes: [u8; 32] = rand::rng().random();
            hex(&bytes)
        };
        let mut sessions = self.sessions.lock();
        sessions.retain(|_, (_, used)| used.elapsed() < SESSION_IDLE);
        sessions.insert(id.clone(), (user.clone(), Instant::now()));
        Ok((id, user))
    }

    /// Ends a session.
    pub fn logout(&self, session: &str) {
        self.sessions.lock().remove(session);
    }
}

/// Lower-case hexadecimal of `bytes`.
#[must_use]
pub fn hex(bytes: &[u8]) -> String {
    use std::fmt::Write;
    bytes.iter().fold(String::new(), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// The value of cookie `name` in a `Cookie` header.
#[must_use]
pub fn cookie<'a>(header: &'a str, name: &str) -> Option<&'a str> {
    header.split(';').find_map(|c| {
        let (k, v) = c.trim().split_once('=')?;
        (k == name).then_some(v)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: IpAddr = IpAddr::V4(std::net::Ipv4Addr::new(10, 0, 0, 1));
    const B: IpAddr = IpAddr::V4(std::net::Ipv4Addr::new(10, 0, 0, 2));

    #[test]
    fn users_files_are_checked_line_by_line() {
        let u = Users::parse("# operators\nalice 0123456789abcdef\n\nbob  fedcba9876543210xyz\n")
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(u.check("0123456789abcdef"), Some("alice"));
        assert_eq!(u.check("fedcba9876543210xyz"), Some("bob"));
        assert_eq!(u.check("0123456789abcdeF"), None);
        assert_eq!(u.check(""), None);
        for (text, why) in [
            (
                "alice short",
                "line 1: the token of `alice` must have at least 16",
            ),
            ("alice", "line 1: expected `<user> <token>`"),
            ("a b c", "line 1: expected `<user> <token>`"),
            ("al/ice 0123456789abcdef", "line 1: user `al/ice`"),
            (
                "a 0123456789abcdef\na 0123456789abcdeg",
                "line 2: user `a` given twice",
            ),
            ("# nobody\n", "no `<user> <token>` line"),
        ] {
            let e = Users::parse(text)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert!(e.starts_with(why), "{text:?}: {e}");
        }
        assert!(Users::single("short").is_err());
    }

    #[test]
    fn the_gate_throttles_wrong_tokens_but_always_admits_valid_ones() {
        let g = Gate::new(Some(
            Users::single("0123456789abcdef").unwrap_or_else(|e| panic!("{e}")),
        ));
        assert_eq!(
            g.admit(A, Some("0123456789abcdef"), None),
            Ok("operator".into())
        );
        assert_eq!(g.admit(A, None, None), Err(Refusal::Unauthorized));
        let (id, user) = g
            .login(A, "0123456789abcdef")
            .unwrap_or_else(|e| panic!("{e:?}"));
        assert_eq!(user, "operator");
        assert_eq!(g.admit(A, None, Some(&id)), Ok("operator".into()));
        g.logout(&id);
        assert_eq!(g.admit(A, None, Some(&id)), Err(Refusal::Unauthorized));
        let (live, _) = g
            .login(A, "0123456789abcdef")
            .unwrap_or_else(|e| panic!("{e:?}"));
        // Five wrong tokens (no credential, or an ended session, do not count): then wrong
        // tokens and requests without one get 429 from that address, not from another; the
        // right token and a live session still pass.
        for _ in 0..5 {
            assert_eq!(
                g.admit(A, Some("wrong-token-0000"), None),
                Err(Refusal::Unauthorized)
            );
        }
        assert!(matches!(
            g.admit(A, Some("wrong-token-0000"), None),
            Err(Refusal::TooMany(_))
        ));
        assert!(matches!(g.admit(A, None, None), Err(Refusal::TooMany(_))));
        assert_eq!(
            g.admit(A, Some("0123456789abcdef"), None),
            Ok("operator".into())
        );
        assert_eq!(g.admit(A, None, Some(&live)), Ok("operator".into()));
        assert!(g.login(A, "0123456789abcdef").is_ok());
        assert_eq!(
            g.admit(B, Some("wrong-token-0000"), None),
            Err(Refusal::Unauthorized)
        );
        // An open gate names the caller `local`.
        assert_eq!(Gate::new(None).admit(A, None, None), Ok("local".into()));
        assert_eq!(
            cookie("a=1; twinmesh_session=xyz; b=2", COOKIE),
            Some("xyz")
        );
        assert_eq!(cookie("a=1", COOKIE), None);
    }
}
