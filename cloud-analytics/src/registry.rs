//! The model registry: trained models ([`models::ModelDocument`]) kept as files
//! `<dir>/<name>/v<N>.json` and served over Zenoh.
//!
//! * `analytics/models/<name>/latest` and `analytics/models/<name>/v<N>`: a get answers with
//!   the model document (wildcards answer once per matching model and version);
//! * `analytics/models/<name>/publish`: a get whose payload is a model document publishes it:
//!   the registry checks it, gives it the next version, writes the file (a temporary file
//!   renamed into place, so a crash never leaves half a model), announces it and answers with
//!   a [`PublishReply`];
//! * `analytics/models/<name>/announce`: a [`ModelAnnouncement`] for every published version,
//!   and for the latest version of every model when the registry starts.

use std::collections::BTreeMap;
use std::future::Future;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use meshlink::{LinkError, ZenohArgs};
use models::ModelDocument;
use parking_lot::Mutex;
use protocol::keys::{self, ParsedKey};
use protocol::messages::analytics::{ModelAnnouncement, PublishReply};
use protocol::messages::twin::ErrorReply;
use protocol::ErrorCode;
use zenoh::bytes::Encoding;
use zenoh::key_expr::KeyExpr;
use zenoh::query::Query;
use zenoh::Session;

/// Registry settings.
#[derive(Debug, Clone)]
pub struct RegistryConfig {
    /// Where the model files live.
    pub dir: PathBuf,
    /// Zenoh flags.
    pub zenoh: ZenohArgs,
}

/// Registry errors.
#[derive(Debug, thiserror::Error)]
pub enum RegistryError {
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// A model file could not be read or written.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
}

/// The models, by name and version (encoded documents).
#[derive(Debug, Default)]
struct Store {
    models: BTreeMap<String, BTreeMap<u32, Arc<Vec<u8>>>>,
    meta: BTreeMap<(String, u32), ModelAnnouncement>,
}

fn announcement(doc: &ModelDocument, published_ns: u64) -> ModelAnnouncement {
    ModelAnnouncement {
        name: doc.name.clone(),
        model_version: doc.model_version,
        algorithm: doc.algorithm.clone(),
        metrics: doc.metrics.clone(),
        dataset_sha256: doc.dataset_sha256.clone(),
        published_ns,
    }
}

fn file_err(path: &Path, e: impl std::fmt::Display) -> RegistryError {
    RegistryError::File {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

/// Loads every `<dir>/<name>/v<N>.json`; a file that is not a valid model of that name and
/// version is an error naming it.
fn load(dir: &Path) -> Result<Store, RegistryError> {
    let mut store = Store::default();
    if !dir.exists() {
        std::fs::create_dir_all(dir).map_err(|e| file_err(dir, e))?;
    }
    for entry in std::fs::read_dir(dir).map_err(|e| file_err(dir, e))? {
        let entry = entry.map_err(|e| file_err(dir, e))?;
        if !entry.path().is_dir() {
            continue;
        }
        let name = entry.file_name().to_string_lossy().into_owned();
        for f in std::fs::read_dir(entry.path()).map_err(|e| file_err(&entry.path(), e))? {
            let path = f.map_err(|e| file_err(&entry.path(), e))?.path();
            let Some(v) = path
                .file_name()
                .and_then(|n| n.to_str())
                .and_then(|n| n.strip_prefix('v'))
                .and_then(|n| n.strip_suffix(".json"))
                .and_then(|n| n.parse::<u32>().ok())
            else {
                continue;
            };
            let bytes = std::fs::read(&path).map_err(|e| file_err(&path, e))?;
            let doc: ModelDocument = protocol::decode(&bytes).map_err(|e| file_err(&path, e))?;
            if doc.name != name || doc.model_version != v {
                return Err(file_err(
                    &path,
                    format!(
                        "holds model `{}` v{}, not `{name}` v{v}",
                        doc.name, doc.model_version
                    ),
                ));
            }
            let modified = std::fs::metadata(&path)
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| t.duration_since(std::time::UNIX_EPOCH).ok())
                .map_or(0, |d| d.as_nanos() as u64);
            store
                .meta
                .insert((name.clone(), v), announcement(&doc, modified));
            store
                .models
                .entry(name.clone())
                .or_default()
                .insert(v, Arc::new(bytes));
        }
    }
    Ok(store)
}

/// A running registry: its queryable. Dropping it undeclares it.
#[derive(Debug)]
pub struct Registry {
    _queryable: zenoh::query::Queryable<()>,
    task: tokio::task::JoinHandle<()>,
}

impl Drop for Registry {
    fn drop(&mut self) {
        self.task.abort();
    }
}

impl Registry {
    /// Loads the models in `dir`, declares the queryable on `session` and announces the
    /// latest version of every model.
    pub async fn start(session: &Session, dir: &Path) -> Result<Self, RegistryError> {
        let store = Arc::new(Mutex::new(load(dir)?));
        let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel::<Query>();
        let queryable = session
            .declare_queryable(keys::MODELS_ALL)
            .callback(move |q| {
                let _ = tx.send(q);
            })
            .await
            .map_err(|e| LinkError::zenoh(format!("declare queryable {}", keys::MODELS_ALL), &e))?;
        let latest: Vec<ModelAnnouncement> = {
            let s = store.lock();
            s.models
                .iter()
                .filter_map(|(n, vs)| vs.keys().next_back().map(|v| (n.clone(), *v)))
                .filter_map(|k| s.meta.get(&k).cloned())
                .collect()
        };
        for a in &latest {
            tracing::info!(
                model = a.name,
                version = a.model_version,
                "serving model {} v{}",
                a.name,
                a.model_version
            );
            announce(session, a).await;
        }
        let session = session.clone();
        let dir = dir.to_owned();
        let task = tokio::spawn(async move {
            while let Some(q) = rx.recv().await {
                handle(&session, &store, &dir, q).await;
            }
        });
        Ok(Self {
            _queryable: queryable,
            task,
        })
    }
}

async fn announce(session: &Session, a: &ModelAnnouncement) {
    match protocol::encode(a) {
        Ok(bytes) => {
            if let Err(e) = session
                .put(keys::model_announce(&a.name), bytes)
                .encoding(Encoding::APPLICATION_JSON)
                .await
            {
                tracing::warn!(model = a.name, "announcing: {e}");
            }
        }
        Err(e) => tracing::warn!(model = a.name, "encoding the announcement: {e}"),
    }
}

async fn reply_error(q: &Query, code: ErrorCode, message: String) {
    tracing::warn!(selector = %q.selector(), code = %code, "{message}");
    let doc = ErrorReply { code, message };
    if let Ok(bytes) = protocol::encode(&doc) {
        if let Err(e) = q
            .reply_err(bytes)
            .encoding(Encoding::APPLICATION_JSON)
            .await
        {
            tracing::warn!("reply failed: {e}");
        }
    }
}

async fn handle(session: &Session, store: &Mutex<Store>, dir: &Path, q: Query) {
    let key = q.key_expr().as_str().to_owned();
    if let Some(ParsedKey::ModelPublish { name }) = keys::parse(&key) {
        if !name.contains('*') {
            return publish(session, store, dir, name, q).await;
        }
    }
    // Answer every (model, version) the query's key expression covers.
    let mut replies: Vec<(String, Arc<Vec<u8>>)> = Vec::new();
    {
        let s = store.lock();
        for (name, versions) in &s.models {
            let mut candidates: Vec<(String, Arc<Vec<u8>>)> = versions
                .iter()
                .map(|(v, b)| (keys::model(name, Some(*v)), Arc::clone(b)))
                .collect();
            if let Some((_, b)) = versions.iter().next_back() {
                candidates.push((keys::model(name, None), Arc::clone(b)));
            }
            for (k, b) in candidates {
                if KeyExpr::new(k.as_str()).is_ok_and(|ke| ke.intersects(q.key_expr())) {
                    replies.push((k, b));
                }
            }
        }
    }
    if replies.is_empty() {
        let known: Vec<String> = {
            let s = store.lock();
            s.models
                .iter()
                .map(|(n, vs)| {
                    let v: Vec<String> = vs.keys().map(|v| format!("v{v}")).collect();
                    format!("{n} ({})", v.join(", "))
                })
                .collect()
        };
        let known = if known.is_empty() {
            "none".to_owned()
        } else {
            known.join("; ")
        };
        return reply_error(
            &q,
            ErrorCode::UnknownModel,
            format!("no model matches `{key}`; the registry has: {known}"),
        )
        .await;
    }
    for (k, bytes) in replies {
        if let Err(e) = q
            .reply(k, bytes.as_slice())
            .encoding(Encoding::APPLICATION_JSON)
            .await
        {
            tracing::warn!("reply failed: {e}");
        }
    }
}

async fn publish(session: &Session, store: &Mutex<Store>, dir: &Path, name: &str, q: Query) {
    let Some(payload) = q.payload().map(|p| p.to_bytes().to_vec()) else {
        return reply_error(
            &q,
            ErrorCode::BadRequest,
            format!(
                "a publish on `{}` needs the model document as the query payload",
                q.key_expr()
            ),
        )
        .await;
    };
    let mut doc: ModelDocument = match protocol::decode(&payload) {
        Ok(d) => d,
        Err(e) => {
            return reply_error(
                &q,
                ErrorCode::BadModel,
                format!("not a valid model document: {e}"),
            )
            .await
        }
    };
    if doc.name != name {
        return reply_error(
            &q,
            ErrorCode::BadModel,
            format!(
                "the document is model `{}`, published on `{name}`",
                doc.name
            ),
        )
        .await;
    }
    let version = {
        let s = store.lock();
        s.models
            .get(name)
            .and_then(|v| v.keys().next_back().copied())
            .unwrap_or(0)
            + 1
    };
    doc.model_version = version;
    let bytes = match protocol::encode(&doc) {
        Ok(b) => b,
        Err(e) => return reply_error(&q, ErrorCode::Internal, e.to_string()).await,
    };
    let folder = dir.join(name);
    let path = folder.join(format!("v{version}.json"));
    let tmp = folder.join(format!(".v{version}.json.tmp"));
    let written = std::fs::create_dir_all(&folder)
        .and_then(|()| std::fs::write(&tmp, &bytes))
        .and_then(|()| std::fs::rename(&tmp, &path));
    if let Err(e) = written {
        return reply_error(&q, ErrorCode::Storage, format!("{}: {e}", path.display())).await;
    }
    let a = announcement(&doc, protocol::time::now_ns());
    {
        let mut s = store.lock();
        s.models
            .entry(name.to_owned())
            .or_default()
            .insert(version, Arc::new(bytes));
        s.meta.insert((name.to_owned(), version), a.clone());
    }
    tracing::info!(
        model = name,
        version,
        "published {name} v{version} ({})",
        path.display()
    );
    announce(session, &a).await;
    let reply = PublishReply { announcement: a };
    match protocol::encode(&reply) {
        Ok(b) => {
            if let Err(e) = q
                .reply(q.key_expr().clone(), b)
                .encoding(Encoding::APPLICATION_JSON)
                .await
            {
                tracing::warn!("reply failed: {e}");
            }
        }
        Err(e) => tracing::warn!("encoding the publish reply: {e}"),
    }
}

/// Runs a registry process until `shutdown` resolves.
pub async fn run(
    config: RegistryConfig,
    shutdown: impl Future<Output = ()>,
) -> Result<(), RegistryError> {
    let session = meshlink::open_session(&config.zenoh).await?;
    let registry = Registry::start(&session, &config.dir).await;
    let result = match registry {
        Ok(r) => {
            shutdown.await;
            drop(r);
            Ok(())
        }
        Err(e) => Err(e),
    };
    if let Err(e) = session.close().await {
        tracing::warn!("closing the zenoh session: {e}");
    }
    result
}
