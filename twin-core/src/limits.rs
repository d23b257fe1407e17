//! What twin-core's listeners defend: the web HMI (`--http`), the Foxglove server
//! (`--foxglove`) and the OPC UA server (`--opcua`) each accept through a [`Front`]:
//!
//! * a cap on the connections of the listener ([`ListenerLimits::max_connections`]) and of one
//!   client address ([`ListenerLimits::max_per_address`]); a connection over a cap is closed at
//!   once;
//! * one budget of open files for all of them ([`Plan`]): at start twin-core raises its soft
//!   `RLIMIT_NOFILE` to the hard limit and keeps [`ListenerLimits::fd_reserve`] files (at most a
//!   quarter of the limit) for Zenoh, the recorder and the rest, so that an e-stop session can
//!   always be opened whatever the listeners' clients hold;
//! * an accept loop that backs off on errors (`EMFILE` and the like) and logs them at most once
//!   per [`LOG_INTERVAL`] with the count of the others ([`RateLog`]);
//! * a header timeout (the HTTP request head, the WebSocket upgrade, the TLS handshake, the OPC
//!   UA `Hello`) and an idle timeout (no byte either way: [`Guarded`]).
//!
//! The Foxglove SDK and async-opcua accept on their own listeners and offer none of this
//! (the Foxglove SDK's accept loop even stops at its first error), so they listen on an
//! ephemeral loopback port and the [`Front`] relays each admitted connection to it
//! ([`relay`]): three open files per connection instead of one, which the budget counts.

mod idle;
mod log;
pub mod relay;

pub use idle::{Guarded, IdleSwitch};
pub use log::{init_tracing, RateLog};

use std::collections::HashMap;
use std::net::{IpAddr, SocketAddr};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};
use std::time::Duration;

use parking_lot::Mutex;
use tokio::net::{TcpListener, TcpStream};

/// Repeated log lines of one kind (accept errors, refused connections) are written at most
/// this often, with the count of those left out.
pub const LOG_INTERVAL: Duration = Duration::from_secs(10);

/// The longest pause of an accept loop after an error (the pauses double from 5 ms).
pub const MAX_ACCEPT_BACKOFF: Duration = Duration::from_secs(1);

/// The listeners' caps and timeouts (one set for the HMI, Foxglove and OPC UA).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ListenerLimits {
    /// The time a client has for its request head, upgrade request, TLS handshake or OPC UA
    /// `Hello` (a silent connection is closed after it).
    pub header_timeout: Duration,
    /// A connection that moves no byte either way this long is closed (the HMI's HTTP
    /// requests are bounded by `header_timeout` and their bodies by this; its WebSocket and
    /// the relayed Foxglove and OPC UA connections by this).
    pub idle_timeout: Duration,
    /// Connections of one client address on one listener at most.
    pub max_per_address: usize,
    /// Connections of one listener at most.
    pub max_connections: usize,
    /// Open files kept out of the listeners' reach (for Zenoh, the recorder and the rest):
    /// at most a quarter of the limit.
    pub fd_reserve: usize,
    /// The largest WebSocket message a Foxglove client may send, bytes (larger ones are
    /// answered with a close frame, 1009 and its reason).
    pub max_client_message: usize,
}

impl Default for ListenerLimits {
    fn default() -> Self {
        Self {
            header_timeout: Duration::from_secs(10),
            idle_timeout: Duration::from_secs(60),
            max_per_address: 32,
            max_connections: 256,
            fd_reserve: 1024,
            max_client_message: 1 << 20,
        }
    }
}

/// Why the open-file limit could not be read or raised.
#[derive(Debug, thiserror::Error)]
pub enum LimitsError {
    /// `getrlimit` or `setrlimit` failed.
    #[error("RLIMIT_NOFILE: {0}")]
    Rlimit(#[from] std::io::Error),
}

/// The open-file limits at start and what the listeners may use of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FdLimits {
    /// The soft limit found at start.
    pub before: u64,
    /// The soft limit now (the hard limit, when it could be raised).
    pub soft: u64,
    /// The hard limit.
    pub hard: u64,
    /// Files open when the plan was made.
    pub open: u64,
    /// Files kept for Zenoh and the rest.
    pub reserve: u64,
    /// Files the listeners' connections may hold together.
    pub budget: usize,
}

impl FdLimits {
    /// The budget of `soft` with `open` files open and `reserve` asked for: the reserve is at
    /// most a quarter of the limit (a low limit still leaves the listeners some room).
    #[must_use]
    pub fn plan(before: u64, soft: u64, hard: u64, open: u64, reserve: usize) -> Self {
        let reserve = (reserve as u64).min(soft / 4);
        let budget = soft.saturating_sub(open.saturating_add(reserve));
        Self {
            before,
            soft,
            hard,
            open,
            reserve,
            budget: usize::try_from(budget).unwrap_or(usize::MAX),
        }
    }
}

/// Raises the soft `RLIMIT_NOFILE` to the hard limit: `(before, now, hard)`.
///
/// # Errors
/// [`LimitsError::Rlimit`] when the limits cannot be read or set.
pub fn raise_nofile() -> Result<(u64, u64, u64), LimitsError> {
    let (before, hard) = rlimit::Resource::NOFILE.get()?;
    let now = rlimit::increase_nofile_limit(hard)?;
    Ok((before, now, hard))
}

/// Files open in this process (`/proc/self/fd`; 0 where it cannot be read).
#[must_use]
pub fn open_files() -> u64 {
    std::fs::read_dir("/proc/self/fd").map_or(0, |d| d.count() as u64)
}

/// The process's listener plan: the settings and the open-file budget shared by every
/// listener's connections.
#[derive(Debug)]
pub struct Plan {
    /// The caps and timeouts.
    pub settings: ListenerLimits,
    /// The open-file limits and the budget.
    pub fds: FdLimits,
    used: AtomicUsize,
}

static PLAN: OnceLock<Plan> = OnceLock::new();

impl Plan {
    fn start(settings: ListenerLimits) -> Self {
        let (before, soft, hard) = match raise_nofile() {
            Ok(l) => l,
            Err(e) => {
                tracing::warn!("open files: {e}; assuming a limit of 1024");
                (1024, 1024, 1024)
            }
        };
        let fds = FdLimits::plan(before, soft, hard, open_files(), settings.fd_reserve);
        tracing::info!(
            "open files: soft limit {soft} (was {before}), hard limit {hard}, {} open; the \
             listeners' connections may hold {}, {} are kept for Zenoh and the rest",
            fds.open,
            fds.budget,
            fds.reserve
        );
        Self {
            settings,
            fds,
            used: AtomicUsize::new(0),
        }
    }

    /// Files the listeners' connections hold now.
    #[must_use]
    pub fn in_use(&self) -> usize {
        self.used.load(Ordering::Relaxed)
    }

    fn take(&self, cost: usize) -> bool {
        self.used
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |u| {
                (u + cost <= self.fds.budget).then_some(u + cost)
            })
            .is_ok()
    }

    fn give(&self, cost: usize) {
        self.used.fetch_sub(cost, Ordering::AcqRel);
    }
}

/// Makes the process's plan with `settings` (raising the open-file limit and logging the
/// limits); the first call decides, later ones return that plan.
pub fn configure(settings: ListenerLimits) -> &'static Plan {
    let plan = PLAN.get_or_init(|| Plan::start(settings));
    if plan.settings != settings {
        tracing::warn!("the listeners' limits were already set; these are ignored: {settings:?}");
    }
    plan
}

/// The process's plan (the default settings when [`configure`] was not called).
pub fn plan() -> &'static Plan {
    PLAN.get_or_init(|| Plan::start(ListenerLimits::default()))
}

/// Why a connection was closed at once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Over {
    Listener,
    Address,
    Files,
}

/// One listener's connections, in all and by client address.
#[derive(Debug)]
struct Caps {
    plan: &'static Plan,
    cost: usize,
    total: usize,
    by_address: HashMap<IpAddr, usize>,
}

/// A connection's place under its listener's caps and in the budget; freed when dropped.
#[derive(Debug)]
pub struct Permit {
    caps: Arc<Mutex<Caps>>,
    ip: IpAddr,
}

impl Drop for Permit {
    fn drop(&mut self) {
        let mut c = self.caps.lock();
        c.total = c.total.saturating_sub(1);
        if let Some(n) = c.by_address.get_mut(&self.ip) {
            *n = n.saturating_sub(1);
            if *n == 0 {
                c.by_address.remove(&self.ip);
            }
        }
        c.plan.give(c.cost);
    }
}

/// An admitted connection.
#[derive(Debug)]
pub struct Admitted {
    /// The client's stream.
    pub stream: TcpStream,
    /// The client's address.
    pub peer: SocketAddr,
    /// Its place under the caps (keep it as long as the connection).
    pub permit: Permit,
}

/// A listener that admits connections under the caps and backs off on accept errors.
#[derive(Debug)]
pub struct Front {
    name: &'static str,
    listener: TcpListener,
    caps: Arc<Mutex<Caps>>,
    settings: ListenerLimits,
    errors: RateLog,
    refused: RateLog,
}

impl Front {
    /// Listens on `addr` for the listener `name` (`web HMI`, `Foxglove`, `OPC UA`), each of
    /// its connections holding `cost` open files.
    ///
    /// # Errors
    /// The address cannot be bound.
    pub async fn bind(name: &'static str, addr: SocketAddr, cost: usize) -> std::io::Result<Self> {
        let listener = TcpListener::bind(addr).await?;
        let plan = plan();
        Ok(Self {
            name,
            listener,
            caps: Arc::new(Mutex::new(Caps {
                plan,
                cost,
                total: 0,
                by_address: HashMap::new(),
            })),
            settings: plan.settings,
            errors: RateLog::new(LOG_INTERVAL),
            refused: RateLog::new(LOG_INTERVAL),
        })
    }

    /// The address it listens on.
    ///
    /// # Errors
    /// The socket has none.
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.listener.local_addr()
    }

    /// The caps and timeouts.
    #[must_use]
    pub fn settings(&self) -> ListenerLimits {
        self.settings
    }

    fn admit(&self, ip: IpAddr) -> Result<Permit, Over> {
        let mut c = self.caps.lock();
        if c.total >= self.settings.max_connections {
            return Err(Over::Listener);
        }
        if c.by_address.get(&ip).copied().unwrap_or(0) >= self.settings.max_per_address {
            return Err(Over::Address);
        }
        if !c.plan.take(c.cost) {
            return Err(Over::Files);
        }
        c.total += 1;
        *c.by_address.entry(ip).or_insert(0) += 1;
        Ok(Permit {
            caps: Arc::clone(&self.caps),
            ip,
        })
    }

    /// The next connection admitted under the caps. Connections over a cap are closed at
    /// once; accept errors pause the loop (5 ms, doubling to [`MAX_ACCEPT_BACKOFF`]); both
    /// are logged at most once per [`LOG_INTERVAL`].
    pub async fn accept(&self) -> Admitted {
        let mut pause = Duration::from_millis(5);
        loop {
            match self.listener.accept().await {
                Ok((stream, peer)) => {
                    pause = Duration::from_millis(5);
                    let ip = peer.ip().to_canonical();
                    match self.admit(ip) {
                        Ok(permit) => {
                            let _ = stream.set_nodelay(true);
                            return Admitted {
                                stream,
                                peer,
                                permit,
                            };
                        }
                        Err(over) => {
                            drop(stream);
                            let s = self.settings;
                            let why = match over {
                                Over::Listener => {
                                    format!("{} connections in all", s.max_connections)
                                }
                                Over::Address => {
                                    format!("{} connections from {ip}", s.max_per_address)
                                }
                                Over::Files => "the open-file budget".to_owned(),
                            };
                            let name = self.name;
                            self.refused.log(|more| {
                                tracing::warn!(
                                    "{name}: closed a connection from {peer} at once: over {why} \
                                     ({more} more closed since the last such line)"
                                );
                            });
                        }
                    }
                }
                Err(e) => {
                    let name = self.name;
                    self.errors.log(|more| {
                        tracing::warn!(
                            "{name}: accept failed: {e}; pausing up to {} ms ({more} more \
                             failures since the last such line)",
                            MAX_ACCEPT_BACKOFF.as_millis()
                        );
                    });
                    tokio::time::sleep(pause).await;
                    pause = (pause * 2).min(MAX_ACCEPT_BACKOFF);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reserve_is_kept_and_at_most_a_quarter_of_a_low_limit() {
        let f = FdLimits::plan(1024, 1_048_576, 1_048_576, 40, 1024);
        assert_eq!(f.reserve, 1024);
        assert_eq!(f.budget, 1_048_576 - 40 - 1024);
        let f = FdLimits::plan(512, 512, 512, 50, 1024);
        assert_eq!(f.reserve, 128);
        assert_eq!(f.budget, 512 - 50 - 128);
        let f = FdLimits::plan(64, 64, 64, 70, 1024);
        assert_eq!(f.budget, 0);
    }

    #[tokio::test]
    async fn a_front_caps_connections_by_address_and_in_all_and_frees_them() {
        let front = Front::bind(
            "test",
            "127.0.0.1:0".parse().unwrap_or_else(|e| panic!("{e}")),
            1,
        )
        .await
        .unwrap_or_else(|e| panic!("{e}"));
        let ip: IpAddr = "10.0.0.1".parse().unwrap_or_else(|e| panic!("{e}"));
        let other: IpAddr = "10.0.0.2".parse().unwrap_or_else(|e| panic!("{e}"));
        let per = front.settings.max_per_address;
        let mut held: Vec<Permit> = (0..per)
            .map(|_| front.admit(ip).unwrap_or_else(|e| panic!("{e:?}")))
            .collect();
        assert_eq!(front.admit(ip).err(), Some(Over::Address));
        held.push(front.admit(other).unwrap_or_else(|e| panic!("{e:?}")));
        held.pop();
        held.pop();
        assert!(front.admit(ip).is_ok());
        drop(held);
        assert_eq!(front.caps.lock().total, 0);
        assert!(front.caps.lock().by_address.is_empty());
    }
}
