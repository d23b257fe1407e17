//! Learned per-robot state that outlives the instance that learned it.
//!
//! The owner of a robot puts what it learns under `twin/@learned/<robot>/<what>`
//! ([`protocol::keys::twin_learned`]): the servo model re-estimated after every execution
//! (`servo-model`, a [`LearnedServoModel`]) and the wiring task's progress (`task`, a
//! [`TaskProgress`]). A Zenoh storage keeps the latest value of each key: zenohd's storage
//! manager with the filesystem backend (`deploy/zenoh/`), on disk, so it outlives twin-core
//! instances and the router's own restarts.
//!
//! When an instance takes a robot on (a `--shard` member acquiring it, or a whole-fleet
//! instance seeing its liveliness token for the first time) it gets `twin/@learned/<robot>/*`
//! and takes back what it has not learned itself in the meantime: its next rehearsal of the
//! robot runs the estimated servo model, not the nominal one, and its mirrored state shows
//! the robot's last task. A task restored while it was still running is marked `interrupted`:
//! nothing continues it. Without a storage the get has no reply and the robot starts from the
//! nominal model; a stored document that does not decode (or a model out of range) is
//! refused, counted and logged, and the robot starts from the nominal model too.

use std::collections::HashSet;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

use meshlink::publish::{Qos, Traffic};
use meshlink::query::{self, Reply};
use meshlink::LinkError;
use parking_lot::Mutex;
use protocol::keys::{self, Learned as What};
use protocol::messages::twin::{LearnedCounts, LearnedServoModel};
use protocol::messages::wiring::TaskProgress;
use protocol::robots::ServoModel;
use protocol::Document;
use tokio::sync::mpsc;
use zenoh::Session;

use crate::mirror::Mirror;
use crate::services::rehearse::ServoModels;

/// How long a restore waits for the storage's replies.
pub const RESTORE_TIMEOUT: Duration = Duration::from_secs(3);

/// Restores in flight at once.
const RESTORES_AT_ONCE: usize = 16;

/// Robots waiting for their restore.
const RESTORE_QUEUE: usize = 65_536;

/// The task states after which nothing runs any more.
const FINISHED: [&str; 3] = ["done", "failed", INTERRUPTED];

/// The state of a restored task that was still running when its owner stopped.
pub const INTERRUPTED: &str = "interrupted";

/// Counters of the learned state.
#[derive(Debug, Default)]
pub struct LearnedStats {
    /// Documents put for the storage.
    pub kept: AtomicU64,
    /// Puts that failed.
    pub keep_failed: AtomicU64,
    /// Robots whose learned state was asked for.
    pub asked: AtomicU64,
    /// Servo models taken back.
    pub models_restored: AtomicU64,
    /// Task progresses taken back.
    pub tasks_restored: AtomicU64,
    /// Stored documents refused (undecodable, an error reply, a model out of range).
    pub refused: AtomicU64,
}

impl LearnedStats {
    /// The counters as the stats document shows them.
    #[must_use]
    pub fn counts(&self) -> LearnedCounts {
        let get = |c: &AtomicU64| c.load(Ordering::Relaxed);
        LearnedCounts {
            kept: get(&self.kept),
            keep_failed: get(&self.keep_failed),
            asked: get(&self.asked),
            models_restored: get(&self.models_restored),
            tasks_restored: get(&self.tasks_restored),
            refused: get(&self.refused),
        }
    }
}

/// Puts what this instance learns and takes back what others learned.
#[derive(Debug)]
pub struct Learned {
    session: Session,
    instance: String,
    models: Arc<ServoModels>,
    mirror: Arc<Mirror>,
    /// Robots asked for (or being asked for) since this instance took them on.
    asked: Mutex<HashSet<String>>,
    queue: mpsc::Sender<String>,
    /// The counters.
    pub stats: LearnedStats,
}

impl Learned {
    /// The learned state of `instance`, and the task that restores robots taken on (it runs
    /// until the returned handle is aborted).
    #[must_use]
    pub fn start(
        session: &Session,
        instance: &str,
        models: Arc<ServoModels>,
        mirror: Arc<Mirror>,
    ) -> (Arc<Self>, tokio::task::JoinHandle<()>) {
        let (queue, rx) = mpsc::channel(RESTORE_QUEUE);
        let learned = Arc::new(Self {
            session: session.clone(),
            instance: instance.to_owned(),
            models,
            mirror,
            asked: Mutex::default(),
            queue,
            stats: LearnedStats::default(),
        });
        let task = tokio::spawn(restore_all(Arc::clone(&learned), rx));
        (learned, task)
    }

    /// This instance took `robot` on: its learned state is restored (once, until
    /// [`Learned::released`]). Never blocks (callable from Zenoh callbacks).
    pub fn taken_on(&self, robot: &str) {
        if !self.asked.lock().insert(robot.to_owned()) {
            return;
        }
        if self.queue.try_send(robot.to_owned()).is_err() {
            self.asked.lock().remove(robot);
            tracing::warn!(robot, "learned state: restore queue full, not restored");
        }
    }

    /// This instance handed `robot` over: it forgets the robot's servo model (the next owner
    /// learns on; a later take-on restores the newest).
    pub fn released(&self, robot: &str) {
        self.asked.lock().remove(robot);
        self.models.forget(robot);
    }

    /// Keeps the servo model estimated from execution `trajectory_id` of `robot`.
    pub async fn keep_model(&self, robot: &str, model: ServoModel, trajectory_id: &str) {
        let doc = LearnedServoModel {
            robot: robot.to_owned(),
            model,
            trajectory_id: trajectory_id.to_owned(),
            estimated_ns: protocol::time::now_ns(),
            instance: self.instance.clone(),
        };
        self.keep(&keys::twin_learned(robot, What::ServoModel), &doc)
            .await;
    }

    /// Keeps the latest progress of the wiring task of `robot`.
    pub async fn keep_task(&self, robot: &str, task: &TaskProgress) {
        self.keep(&keys::twin_learned(robot, What::Task), task)
            .await;
    }

    async fn keep<T: Document>(&self, key: &str, doc: &T) {
        let result = match protocol::encode(doc) {
            Ok(bytes) => self
                .session
                .put(key, bytes)
                .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
                .priority(Traffic::Event.priority())
                .congestion_control(Traffic::Event.congestion_control())
                .timestamp(self.session.new_timestamp())
                .await
                .map_err(|e| LinkError::zenoh(format!("put {key}"), &e)),
            Err(e) => Err(e.into()),
        };
        match result {
            Ok(()) => self.stats.kept.fetch_add(1, Ordering::Relaxed),
            Err(e) => {
                tracing::warn!("learned state: {e}");
                self.stats.keep_failed.fetch_add(1, Ordering::Relaxed)
            }
        };
    }

    /// Gets what the storage keeps about `robot` and takes back what this instance has not
    /// learned itself since it took the robot on.
    pub async fn restore(&self, robot: &str) {
        let model_key = keys::twin_learned(robot, What::ServoModel);
        let task_key = keys::twin_learned(robot, What::Task);
        let (models, tasks) = tokio::join!(
            query::get::<LearnedServoModel>(&self.session, &model_key, RESTORE_TIMEOUT),
            query::get::<TaskProgress>(&self.session, &task_key, RESTORE_TIMEOUT),
        );
        if !self.asked.lock().contains(robot) {
            // Handed over again while the storage answered.
            return;
        }
        let model = self
            .accepted(robot, models)
            .into_iter()
            .filter(|m| match m.model.validate() {
                Ok(()) => true,
                Err(why) => {
                    self.refuse(robot, &model_key, &why);
                    false
                }
            })
            .max_by_key(|m| m.estimated_ns);
        if let Some(m) = model {
            if self.models.restore(robot, m.model) {
                self.stats.models_restored.fetch_add(1, Ordering::Relaxed);
                tracing::info!(
                    robot,
                    from = %m.instance,
                    trajectory = %m.trajectory_id,
                    "learned state: servo model restored ({:?})",
                    m.model
                );
            }
        }
        if let Some(mut task) = self.accepted(robot, tasks).into_iter().next() {
            if !FINISHED.contains(&task.state.as_str()) {
                INTERRUPTED.clone_into(&mut task.state);
            }
            if self.mirror.restore_task(robot, task) {
                self.stats.tasks_restored.fetch_add(1, Ordering::Relaxed);
                tracing::info!(robot, "learned state: wiring task progress restored");
            }
        }
    }

    /// The documents of a restore's replies; the rest refused and counted.
    fn accepted<T>(&self, robot: &str, replies: Result<Vec<Reply<T>>, LinkError>) -> Vec<T> {
        match replies {
            Ok(replies) => replies
                .into_iter()
                .filter_map(|r| match r {
                    Reply::Doc { doc, .. } => Some(doc),
                    Reply::Error(e) => {
                        self.refuse(robot, "", &format!("{}: {}", e.code, e.message));
                        None
                    }
                    Reply::Undecodable { key, error } => {
                        self.refuse(robot, &key, &error.to_string());
                        None
                    }
                })
                .collect(),
            Err(e) => {
                tracing::warn!(robot, "learned state: {e}");
                Vec::new()
            }
        }
    }

    fn refuse(&self, robot: &str, key: &str, why: &str) {
        self.stats.refused.fetch_add(1, Ordering::Relaxed);
        tracing::warn!(robot, key, "learned state refused: {why}");
    }
}

/// Restores every robot taken on, [`RESTORES_AT_ONCE`] at a time.
async fn restore_all(learned: Arc<Learned>, mut rx: mpsc::Receiver<String>) {
    let mut running = tokio::task::JoinSet::new();
    while let Some(robot) = rx.recv().await {
        while running.len() >= RESTORES_AT_ONCE {
            running.join_next().await;
        }
        learned.stats.asked.fetch_add(1, Ordering::Relaxed);
        let l = Arc::clone(&learned);
        running.spawn(async move { l.restore(&robot).await });
        while running.try_join_next().is_some() {}
    }
}
