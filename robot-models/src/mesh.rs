//! Robot models over the mesh. A node serves every model it runs or mirrors
//! ([`serve`]: `robots/<model>/index` and `robots/<model>/files/**`); a node meeting a model it
//! lacks fetches it ([`fetch`]), checks the folder's hash, loads it with the same loader as a
//! folder on disk and registers it as a robot kind ([`ensure`]). A model whose name the node
//! knows with another hash is refused, never mixed.

use std::time::Duration;

use protocol::messages::model::{ModelFileEntry, RobotModelIndex};
use protocol::robot_model::{self, ModelError, ModelFiles, RobotModel};
use protocol::robots::RegisterError;
use protocol::{keys, RobotKind};
use zenoh::query::{ConsolidationMode, Query};
use zenoh::Session;

/// Why a model could not be fetched or served.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// Zenoh failed.
    #[error("{what}: {message}")]
    Zenoh {
        /// What was being done.
        what: String,
        /// Zenoh's message.
        message: String,
    },
    /// Nobody serves the model.
    #[error("no node serves the robot model `{0}` (robots/{0}/index)")]
    NotServed(String),
    /// The index or a file did not come.
    #[error("robot model `{model}`: {message}")]
    Incomplete {
        /// The model.
        model: String,
        /// What is missing.
        message: String,
    },
    /// The files do not hash to what the index says.
    #[error("robot model `{model}`: the files hash to {got}, the index says {expected}")]
    HashMismatch {
        /// The model.
        model: String,
        /// The index's hash.
        expected: String,
        /// What the files give.
        got: String,
    },
    /// The served model is another version than the one wanted.
    #[error("robot model `{model}` is served as {served:?}, not as {wanted}")]
    NotThisVersion {
        /// The model.
        model: String,
        /// The hash wanted.
        wanted: String,
        /// The hashes served.
        served: Vec<String>,
    },
    /// The fetched folder is not a valid model.
    #[error(transparent)]
    Model(#[from] Box<ModelError>),
    /// It cannot become a robot kind here (another model of the name is known).
    #[error(transparent)]
    Register(#[from] RegisterError),
}

fn zerr(what: impl Into<String>) -> impl FnOnce(zenoh::Error) -> MeshError {
    let what = what.into();
    move |e| MeshError::Zenoh {
        what,
        message: e.to_string(),
    }
}

/// The index of a loaded model.
#[must_use]
pub fn index_of(model: &RobotModel) -> RobotModelIndex {
    RobotModelIndex {
        name: model.name.clone(),
        hash: model.hash.clone(),
        files: model
            .files
            .iter()
            .map(|(path, bytes)| ModelFileEntry {
                path: path.to_owned(),
                bytes: bytes.len() as u64,
            })
            .collect(),
    }
}

/// The queryables serving some models; dropping it stops serving.
#[derive(Debug)]
pub struct Served {
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl Drop for Served {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
    }
}

/// What one of a model's queryables answers.
#[derive(Debug, Clone, Copy)]
enum Serving {
    /// `robots/<model>/index`, also for wildcard queries (`robots/*/index`).
    Index,
    /// `robots/<model>/files/**`: a file, asked by its exact key.
    Files,
}

async fn answer(query: Query, kind: RobotKind, serving: Serving, index: &[u8]) {
    let asked = query.key_expr().as_str().to_owned();
    let result = match serving {
        // The query's key may be a wildcard: the reply is on the model's own key.
        Serving::Index => {
            query
                .reply(keys::robot_model_index(kind.as_str()), index.to_vec())
                .encoding(zenoh::bytes::Encoding::APPLICATION_JSON)
                .await
        }
        Serving::Files => {
            let prefix = format!("robots/{kind}/files/");
            match asked
                .strip_prefix(&prefix)
                .and_then(|path| kind.model().files.get(path))
            {
                Some(bytes) => {
                    query
                        .reply(asked.clone(), bytes.to_vec())
                        .encoding(zenoh::bytes::Encoding::APPLICATION_OCTET_STREAM)
                        .await
                }
                // Not one file of this model by its exact key (a wildcard, another model's
                // path): no reply, a model is fetched file by file.
                None => Ok(()),
            }
        }
    };
    if let Err(e) = result {
        tracing::warn!(key = %asked, "serving a robot model: {e}");
    }
}

/// Serves `kinds`' models on the mesh until the returned value is dropped.
///
/// # Errors
/// A queryable could not be declared.
pub async fn serve(session: &Session, kinds: &[RobotKind]) -> Result<Served, MeshError> {
    let mut tasks = Vec::new();
    for &kind in kinds {
        let index = protocol::encode(&index_of(kind.model())).map_err(|e| MeshError::Zenoh {
            what: format!("encoding the index of {kind}"),
            message: e.to_string(),
        })?;
        for (key, serving) in [
            (keys::robot_model_index(kind.as_str()), Serving::Index),
            (keys::robot_model_files_all(kind.as_str()), Serving::Files),
        ] {
            let queryable = session
                .declare_queryable(key.clone())
                .await
                .map_err(zerr(format!("declaring {key}")))?;
            let index = index.clone();
            tasks.push(tokio::spawn(async move {
                while let Ok(query) = queryable.recv_async().await {
                    answer(query, kind, serving, &index).await;
                }
            }));
        }
    }
    Ok(Served { tasks })
}

/// The indexes served on `selector` (`robots/<model>/index`, `robots/*/index`), every
/// server's reply.
///
/// # Errors
/// The query could not be sent.
pub async fn indexes(
    session: &Session,
    selector: &str,
    timeout: Duration,
) -> Result<Vec<RobotModelIndex>, MeshError> {
    let replies = session
        .get(selector)
        .consolidation(ConsolidationMode::None)
        .timeout(timeout)
        .await
        .map_err(zerr(format!("get {selector}")))?;
    let mut out = Vec::new();
    while let Ok(reply) = replies.recv_async().await {
        if let Ok(sample) = reply.result() {
            match protocol::decode::<RobotModelIndex>(&sample.payload().to_bytes()) {
                Ok(i) if robot_model::is_model_name(&i.name) => out.push(i),
                Ok(i) => {
                    tracing::warn!(name = %i.name, "a served robot model index names no model");
                }
                Err(e) => tracing::warn!(key = %sample.key_expr(), "a robot model index: {e}"),
            }
        }
    }
    Ok(out)
}

/// Fetches the model `name` from the mesh (the version with `hash` when given), checks the
/// files against the index's hash and loads it.
///
/// # Errors
/// Nobody serves it, a file is missing, the hash disagrees, or the folder is not a model.
pub async fn fetch(
    session: &Session,
    name: &str,
    hash: Option<&str>,
    timeout: Duration,
) -> Result<RobotModel, MeshError> {
    let served = indexes(session, &keys::robot_model_index(name), timeout).await?;
    let served: Vec<RobotModelIndex> = served.into_iter().filter(|i| i.name == name).collect();
    let index = match hash {
        Some(h) => served
            .iter()
            .find(|i| i.hash == h)
            .cloned()
            .ok_or_else(|| {
                if served.is_empty() {
                    MeshError::NotServed(name.to_owned())
                } else {
                    MeshError::NotThisVersion {
                        model: name.to_owned(),
                        wanted: h.to_owned(),
                        served: served.iter().map(|i| i.hash.clone()).collect(),
                    }
                }
            })?,
        None => served
            .first()
            .cloned()
            .ok_or_else(|| MeshError::NotServed(name.to_owned()))?,
    };
    let incomplete = |message: String| MeshError::Incomplete {
        model: name.to_owned(),
        message,
    };
    let mut files = ModelFiles::new();
    for entry in &index.files {
        let key = keys::robot_model_file(name, &entry.path);
        let replies = session
            .get(&key)
            .consolidation(ConsolidationMode::None)
            .timeout(timeout)
            .await
            .map_err(zerr(format!("get {key}")))?;
        // Every server's reply is read (the channel stays open until the query ends); the
        // first of the indexed size is taken, the folder's hash checks them all below.
        let mut got = None;
        while let Ok(reply) = replies.recv_async().await {
            if let (Ok(sample), None) = (reply.result(), &got) {
                let bytes = sample.payload().to_bytes().into_owned();
                if bytes.len() as u64 == entry.bytes {
                    got = Some(bytes);
                }
            }
        }
        let bytes = got.ok_or_else(|| incomplete(format!("{} did not come", entry.path)))?;
        files
            .insert(&entry.path, bytes)
            .map_err(|e| incomplete(e.to_string()))?;
    }
    let got = files.hash();
    if got != index.hash {
        return Err(MeshError::HashMismatch {
            model: name.to_owned(),
            expected: index.hash,
            got,
        });
    }
    Ok(robot_model::load(name, files).map_err(Box::new)?)
}

/// The kind of model `name`: known already (with `hash`, when given), or fetched from the mesh
/// and registered.
///
/// # Errors
/// The model is known with another hash, or it cannot be fetched.
pub async fn ensure(
    session: &Session,
    name: &str,
    hash: Option<&str>,
    timeout: Duration,
) -> Result<RobotKind, MeshError> {
    if let Some(kind) = RobotKind::find(name) {
        return match hash {
            Some(h) if h != kind.model().hash => {
                Err(MeshError::Register(RegisterError::Conflict {
                    name: name.to_owned(),
                    have: kind.model().hash.clone(),
                    offered: h.to_owned(),
                }))
            }
            _ => Ok(kind),
        };
    }
    let model = fetch(session, name, hash, timeout).await?;
    let kind = RobotKind::register(model)?;
    tracing::info!(model = name, hash = %kind.model().hash, "robot model fetched from the mesh");
    Ok(kind)
}

/// Fetches and registers every model served on the mesh that this process lacks; returns the
/// new kinds. A model served under a known name with another hash is skipped with a warning.
///
/// # Errors
/// The listing query failed.
pub async fn sync(session: &Session, timeout: Duration) -> Result<Vec<RobotKind>, MeshError> {
    // A fresh session learns the mesh's queryables by gossip: a get sent before reaches
    // nobody, so an empty answer is asked again until `timeout` (every node serves at least
    // the models it runs; none at all is nothing to fetch).
    let deadline = tokio::time::Instant::now() + timeout;
    let served = loop {
        let served = indexes(session, keys::ROBOT_MODEL_INDEX_ALL, timeout).await?;
        if !served.is_empty() || tokio::time::Instant::now() >= deadline {
            break served;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    };
    let mut new = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    for index in served {
        if !seen.insert((index.name.clone(), index.hash.clone())) {
            continue;
        }
        match RobotKind::find(&index.name) {
            Some(k) if k.model().hash == index.hash => {}
            Some(k) => tracing::warn!(
                model = %index.name,
                have = %k.model().hash,
                served = %index.hash,
                "a robot model is served with other files than this node's: not taken"
            ),
            None => match ensure(session, &index.name, Some(&index.hash), timeout).await {
                Ok(k) => new.push(k),
                Err(e) => tracing::warn!(model = %index.name, "fetching a robot model: {e}"),
            },
        }
    }
    Ok(new)
}
