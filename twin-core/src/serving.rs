//! twin-core's queryables: every service is declared through [`serve`] (or
//! [`serve_concurrently`] for `execute`, `wire`, `drive` and the command services, whose
//! answers last as long as a motion or wait for a controller),
//! answered from a task, never from Zenoh's callback threads. A query naming a robot another
//! shard member owns is let go without a reply (its owner answers).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use meshlink::LinkError;
use protocol::keys;
use zenoh::bytes::Encoding;
use zenoh::query::Query;
use zenoh::Session;

use crate::config::TwinConfig;
use crate::execute::Executor;
use crate::intake::Intake;
use crate::mirror::Mirror;
use crate::node::TwinError;
use crate::services::{self, stats::QueryCounters, ServiceReply};
use crate::shard::Shard;

/// A service answering a query from its key expression and request payload.
type RequestService = fn(&Mirror, &zenoh::key_expr::KeyExpr<'_>, Option<&[u8]>) -> ServiceReply;

/// Declares the twin's queryables; each is answered from its own task.
pub(crate) async fn declare_services(
    session: &Session,
    executor: Executor,
    shard: Arc<Shard>,
    (analytics, intake): (&crate::analytics::Analytics, &Arc<Intake>),
    config: &TwinConfig,
    ros2: Vec<(&'static str, Arc<ros2_gateway::GatewayStats>)>,
) -> Result<Vec<tokio::task::JoinHandle<()>>, TwinError> {
    let (mirror, models) = (&Arc::clone(&executor.mirror), &Arc::clone(&executor.models));
    let learned = Arc::clone(&executor.learned);
    let counters = Arc::new((AtomicU64::new(0), AtomicU64::new(0)));
    let mut tasks = Vec::new();
    let (m, sh) = (Arc::clone(mirror), Arc::clone(&shard));
    tasks.push(
        serve(
            session,
            Service::answers(keys::TWIN_STATE_ALL),
            (Arc::clone(&counters), Arc::clone(&shard)),
            move |q| {
                services::state::answer(&m, q.key_expr(), q.parameters().as_str(), |r| sh.owns(r))
            },
        )
        .await?,
    );
    // The request/reply services: the request is the query payload.
    let requests: [(Service, RequestService); 3] = [
        (
            Service::answers(keys::TWIN_FK_ALL),
            services::kinematics::fk,
        ),
        (
            Service::answers(keys::TWIN_IK_ALL),
            services::kinematics::ik,
        ),
        (
            Service::recorded(keys::TWIN_PLAN_ALL),
            services::plan::answer,
        ),
    ];
    for (service, answer) in requests {
        let m = Arc::clone(mirror);
        tasks.push(
            serve(
                session,
                service,
                (Arc::clone(&counters), Arc::clone(&shard)),
                move |q| {
                    let payload = q.payload().map(|p| p.to_bytes().into_owned());
                    vec![answer(&m, q.key_expr(), payload.as_deref())]
                },
            )
            .await?,
        );
    }

    let (m, sm) = (Arc::clone(mirror), Arc::clone(models));
    tasks.push(
        serve(
            session,
            Service::recorded(keys::TWIN_REHEARSE_ALL),
            (Arc::clone(&counters), Arc::clone(&shard)),
            move |q| {
                let payload = q.payload().map(|p| p.to_bytes().into_owned());
                vec![services::rehearse::answer(
                    &m,
                    &sm,
                    q.key_expr(),
                    payload.as_deref(),
                )]
            },
        )
        .await?,
    );

    tasks.extend(
        declare_long_services(
            session,
            executor,
            config.safety.enabled,
            (Arc::clone(&counters), Arc::clone(&shard)),
        )
        .await?,
    );

    tasks.extend(
        declare_model_and_stats_services(
            session,
            (mirror, &shard, &counters),
            (analytics, intake, learned),
            &config.instance,
            ros2,
        )
        .await?,
    );
    Ok(tasks)
}

/// Declares the deployed models' services (`diagnosis`, `clamp`) and this instance's stats.
async fn declare_model_and_stats_services(
    session: &Session,
    (mirror, shard, counters): (&Arc<Mirror>, &Arc<Shard>, &Arc<(AtomicU64, AtomicU64)>),
    (analytics, intake, learned): (
        &crate::analytics::Analytics,
        &Arc<Intake>,
        Arc<crate::learned::Learned>,
    ),
    instance: &str,
    ros2: Vec<(&'static str, Arc<ros2_gateway::GatewayStats>)>,
) -> Result<Vec<tokio::task::JoinHandle<()>>, TwinError> {
    let mut tasks = Vec::new();
    let shard = Arc::clone(shard);
    let counters = Arc::clone(counters);
    // The deployed models' services.
    let (latest, deployed, sh) = (
        Arc::clone(&analytics.latest),
        Arc::clone(&analytics.deployed),
        Arc::clone(&shard),
    );
    tasks.push(
        serve(
            session,
            Service::answers(keys::TWIN_DIAGNOSIS_ALL),
            (Arc::clone(&counters), Arc::clone(&shard)),
            move |q| crate::analytics::diagnosis(q.key_expr(), &latest, &deployed, &sh),
        )
        .await?,
    );
    let (m, deployed) = (Arc::clone(mirror), Arc::clone(&analytics.deployed));
    tasks.push(
        serve(
            session,
            Service::answers(keys::TWIN_CLAMP_ALL),
            (Arc::clone(&counters), Arc::clone(&shard)),
            move |q| {
                vec![crate::analytics::clamp(
                    q,
                    &m,
                    deployed.gripper().as_deref(),
                )]
            },
        )
        .await?,
    );

    let stats_key = keys::twin_stats(instance);
    let (m, c, sh, instance, intake, learned) = (
        Arc::clone(mirror),
        Arc::clone(&counters),
        Arc::clone(&shard),
        instance.to_owned(),
        Arc::clone(intake),
        learned,
    );
    // The stats are every role's to read; resetting them is a key of its own
    // (`twin/@core/<instance>/reset`), which the access control grants to the commanding
    // roles only: the stats refuse `reset=true`.
    let reset_key = keys::twin_stats_reset(&instance);
    let answer = Arc::new(move |parameters: &str| {
        let counts = QueryCounters {
            queries: c.0.load(Ordering::Relaxed),
            errors: c.1.load(Ordering::Relaxed),
        };
        services::stats::answer(
            &m,
            &sh,
            (&intake, &learned, &ros2),
            &instance,
            parameters,
            counts,
        )
    });
    let (read, reset) = (Arc::clone(&answer), answer);
    let (reset_hint, reset_reply) = (reset_key.clone(), reset_key.clone());
    tasks.push(
        serve(
            session,
            Service::answers(stats_key),
            (Arc::clone(&counters), Arc::clone(&shard)),
            move |q| {
                let parameters = q.parameters().as_str();
                if asks_reset(parameters) {
                    return vec![services::error_reply(
                        protocol::ErrorCode::BadParameters,
                        format!("the stats are read-only: get {reset_hint} to read and reset them"),
                    )];
                }
                vec![read(parameters)]
            },
        )
        .await?,
    );
    tasks.push(
        serve(
            session,
            Service::answers(reset_key),
            (Arc::clone(&counters), shard),
            // The stats document, answered on the reset key the query named.
            move |_| {
                vec![match reset("reset=true") {
                    ServiceReply::Ok { payload, .. } => ServiceReply::Ok {
                        key: reset_reply.clone(),
                        payload,
                    },
                    err @ ServiceReply::Err(_) => err,
                }]
            },
        )
        .await?,
    );
    Ok(tasks)
}

/// True when stats parameters ask for a reset (`reset`, `reset=true`, or anything but
/// `reset=false`).
fn asks_reset(parameters: &str) -> bool {
    parameters
        .split(';')
        .filter_map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            (k == "reset").then_some(v)
        })
        .any(|v| v != "false")
}

/// The query counters (queries, errors) and the shard that decides which queries to answer.
type Gate = (Arc<(AtomicU64, AtomicU64)>, Arc<Shard>);

/// A twin service: its queryable's key expression, and whether its successful answers are
/// also published on `twin/<robot>/plans` (so that a recording holds every plan, rehearsal,
/// execution and wiring report).
#[derive(Debug, Clone)]
struct Service {
    key: String,
    published_on_plans: bool,
}

impl Service {
    /// A service whose answers go to the asker only.
    fn answers(key: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            published_on_plans: false,
        }
    }

    /// A service whose successful answers are also published on `twin/<robot>/plans`.
    fn recorded(key: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            published_on_plans: true,
        }
    }
}

/// Declares the queryable of `service` and answers its queries from a task with `answer`; a
/// query naming a robot another shard member owns is let go without a reply (its owner
/// answers).
async fn serve(
    session: &Session,
    service: Service,
    (counters, shard): Gate,
    answer: impl Fn(&Query) -> Vec<ServiceReply> + Send + 'static,
) -> Result<tokio::task::JoinHandle<()>, TwinError> {
    let Service {
        key,
        published_on_plans,
    } = service;
    let queryable = session
        .declare_queryable(key.clone())
        .await
        .map_err(|e| LinkError::zenoh(format!("declare queryable {key}"), &e))?;
    let session = session.clone();
    Ok(tokio::spawn(async move {
        while let Ok(query) = queryable.recv_async().await {
            if !shard.answers(query.key_expr().as_str()) {
                continue;
            }
            let replies = answer(&query);
            send(&session, published_on_plans, &query, replies, &counters).await;
        }
    }))
}

/// Declares `execute`, `wire` and `drive`, whose answers take as long as a motion.
async fn declare_long_services(
    session: &Session,
    executor: Executor,
    interlocks: bool,
    (counters, shard): Gate,
) -> Result<Vec<tokio::task::JoinHandle<()>>, TwinError> {
    let mut tasks = vec![
        serve_concurrently(
            session,
            Service::recorded(keys::TWIN_WIRE_ALL),
            LongService::Wire(crate::wire::Wiring {
                exec: executor.clone(),
                interlocks,
            }),
            (Arc::clone(&counters), Arc::clone(&shard)),
        )
        .await?,
        serve_concurrently(
            session,
            Service::recorded(keys::TWIN_DRIVE_ALL),
            LongService::Drive(crate::services::drive::Driver {
                session: session.clone(),
                mirror: Arc::clone(&executor.mirror),
                issuer: executor.issuer.clone(),
            }),
            (Arc::clone(&counters), Arc::clone(&shard)),
        )
        .await?,
    ];
    // The command services (`twin/<robot>/estop`, `twist`, ...): an e-stop waits for its
    // controller's confirmation, concurrently with every other query.
    let commander = Arc::new(LongService::Command(crate::services::command::Commander {
        session: session.clone(),
        mirror: Arc::clone(&executor.mirror),
        issuer: executor.issuer.clone(),
    }));
    for kind in keys::TWIN_COMMAND_KINDS {
        tasks.push(
            serve_shared(
                session,
                Service::answers(keys::twin_command_all(kind)),
                Arc::clone(&commander),
                (Arc::clone(&counters), Arc::clone(&shard)),
            )
            .await?,
        );
    }
    tasks.push(
        serve_concurrently(
            session,
            Service::recorded(keys::TWIN_EXECUTE_ALL),
            LongService::Execute(executor),
            (counters, shard),
        )
        .await?,
    );
    Ok(tasks)
}

/// A service whose answers take as long as a motion.
#[derive(Debug)]
enum LongService {
    /// `twin/<robot>/execute`.
    Execute(Executor),
    /// `twin/<robot>/wire`.
    Wire(crate::wire::Wiring),
    /// `twin/<robot>/drive`.
    Drive(crate::services::drive::Driver),
    /// `twin/<robot>/estop`, `twist`, `gripper`, `mode`, `fault`.
    Command(crate::services::command::Commander),
}

impl LongService {
    async fn answer(
        &self,
        key_expr: &zenoh::key_expr::KeyExpr<'_>,
        parameters: &str,
        payload: Option<&[u8]>,
    ) -> ServiceReply {
        match self {
            Self::Execute(e) => e.answer(key_expr, payload).await,
            Self::Wire(w) => w.answer(key_expr, payload).await,
            Self::Drive(d) => d.answer(key_expr, payload).await,
            Self::Command(c) => c.answer(key_expr, parameters, payload).await,
        }
    }
}

/// Declares a long service (execute, wire, drive): every query runs in its own task (it
/// lasts as long as the motion), so robots move concurrently.
async fn serve_concurrently(
    session: &Session,
    service: Service,
    executor: LongService,
    gate: Gate,
) -> Result<tokio::task::JoinHandle<()>, TwinError> {
    serve_shared(session, service, Arc::new(executor), gate).await
}

/// [`serve_concurrently`] with a service that answers several queryables.
async fn serve_shared(
    session: &Session,
    service: Service,
    executor: Arc<LongService>,
    (counters, shard): Gate,
) -> Result<tokio::task::JoinHandle<()>, TwinError> {
    let Service {
        key,
        published_on_plans,
    } = service;
    let queryable = session
        .declare_queryable(key.clone())
        .await
        .map_err(|e| LinkError::zenoh(format!("declare queryable {key}"), &e))?;
    let session = session.clone();
    Ok(tokio::spawn(async move {
        while let Ok(query) = queryable.recv_async().await {
            if !shard.answers(query.key_expr().as_str()) {
                continue;
            }
            let (executor, counters) = (Arc::clone(&executor), Arc::clone(&counters));
            let session = session.clone();
            tokio::spawn(async move {
                let payload = query.payload().map(|p| p.to_bytes().into_owned());
                tracing::info!(selector = %query.selector(), "requested");
                let reply = executor
                    .answer(
                        query.key_expr(),
                        query.parameters().as_str(),
                        payload.as_deref(),
                    )
                    .await;
                if let ServiceReply::Err(e) = &reply {
                    tracing::info!(
                        selector = %query.selector(),
                        "refused: {}",
                        String::from_utf8_lossy(e)
                    );
                }
                send(&session, published_on_plans, &query, vec![reply], &counters).await;
            });
        }
    }))
}

/// Sends a service's replies; the successful ones of a [`Service::recorded`] service are also
/// published on `twin/<robot>/plans`.
async fn send(
    session: &Session,
    published_on_plans: bool,
    query: &Query,
    replies: Vec<ServiceReply>,
    counters: &(AtomicU64, AtomicU64),
) {
    counters.0.fetch_add(1, Ordering::Relaxed);
    for r in replies {
        let result = match r {
            ServiceReply::Ok { key, payload } => {
                let robot = keys::parse(&key).and_then(|k| k.robot());
                if let (true, Some(robot)) = (published_on_plans, robot) {
                    if let Err(e) = session
                        .put(keys::twin_plans(robot), payload.clone())
                        .encoding(Encoding::APPLICATION_JSON)
                        .await
                    {
                        tracing::warn!(robot, "publishing the plan: {e}");
                    }
                }
                query
                    .reply(key, payload)
                    .encoding(Encoding::APPLICATION_JSON)
                    .await
            }
            ServiceReply::Err(payload) => {
                counters.1.fetch_add(1, Ordering::Relaxed);
                query
                    .reply_err(payload)
                    .encoding(Encoding::APPLICATION_JSON)
                    .await
            }
        };
        if let Err(e) = result {
            tracing::warn!(selector = %query.selector(), "reply failed: {e}");
        }
    }
}
