//! Robot model folders on disk: [`read_folder`] reads a folder's files into
//! [`protocol::robot_model::ModelFiles`], [`load_folder`] loads and checks it as a model
//! named after the folder, and [`Catalog`] holds the models of `--models <dir>` (each
//! sub-folder holding a URDF is a model) beside the built-in ones.
//!
//! [`mesh`] serves the models a node runs over Zenoh and fetches the ones it lacks.
//!
//! Checking what a folder says is `protocol::robot_model::load`'s job (no I/O there); this
//! crate only reads files (refusing anything that would leave the folder) and moves them.

pub mod mesh;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use protocol::robot_model::{self, FilesError, ModelError, ModelFiles, RobotModel};
use protocol::RobotKind;

/// Why a folder cannot be read or loaded as a model.
#[derive(Debug, thiserror::Error)]
pub enum FolderError {
    /// A file or directory could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
    /// A symbolic link that points outside the folder.
    #[error("{0}: a symbolic link leaving the model folder")]
    LinkOutside(PathBuf),
    /// A path or size the model files refuse.
    #[error("{folder}: {source}")]
    Files {
        /// The folder.
        folder: PathBuf,
        /// Why.
        source: FilesError,
    },
    /// The folder has no usable name.
    #[error("{0}: the folder's name is not UTF-8 text")]
    Name(PathBuf),
    /// The folder is not a valid model.
    #[error("{folder}: {source}")]
    Model {
        /// The folder.
        folder: PathBuf,
        /// What is wrong, with file, element and field.
        source: Box<ModelError>,
    },
    /// A model that cannot become a robot kind of this process.
    #[error("{folder}: {source}")]
    Register {
        /// Where the model was found.
        folder: String,
        /// Why.
        source: protocol::robots::RegisterError,
    },
    /// Two folders give a model of one name with different files.
    #[error("model `{name}` is given twice with different files: {first} and {second}")]
    Conflict {
        /// The model's name.
        name: String,
        /// Where it was first found (or `built-in`).
        first: String,
        /// Where it was found again.
        second: String,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> FolderError + '_ {
    move |source| FolderError::Io {
        path: path.to_owned(),
        source,
    }
}

/// Reads every file under `folder` (hidden files and folders skipped, symbolic links followed
/// only when they stay inside), with `/`-separated relative paths.
///
/// # Errors
/// A file that cannot be read, a link leaving the folder, or a folder over the size limits.
pub fn read_folder(folder: &Path) -> Result<ModelFiles, FolderError> {
    let root = folder.canonicalize().map_err(io(folder))?;
    let mut files = ModelFiles::new();
    let mut stack = vec![root.clone()];
    while let Some(dir) = stack.pop() {
        let mut entries: Vec<_> = std::fs::read_dir(&dir)
            .map_err(io(&dir))?
            .collect::<Result<_, _>>()
            .map_err(io(&dir))?;
        entries.sort_by_key(std::fs::DirEntry::file_name);
        for entry in entries {
            let name = entry.file_name();
            if name.to_string_lossy().starts_with('.') {
                continue;
            }
            let path = entry.path();
            let real = path.canonicalize().map_err(io(&path))?;
            if !real.starts_with(&root) {
                return Err(FolderError::LinkOutside(path));
            }
            let meta = std::fs::metadata(&real).map_err(io(&path))?;
            if meta.is_dir() {
                stack.push(path);
            } else if meta.is_file() {
                let rel = path
                    .strip_prefix(&root)
                    .or_else(|_| path.strip_prefix(folder))
                    .unwrap_or(&path);
                let rel: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                let bytes = std::fs::read(&real).map_err(io(&path))?;
                files
                    .insert(&rel.join("/"), bytes)
                    .map_err(|source| FolderError::Files {
                        folder: folder.to_owned(),
                        source,
                    })?;
            }
        }
    }
    Ok(files)
}

/// Loads the model in `folder`, named after the folder.
///
/// # Errors
/// A read failure, or the loader's error naming the file, element and field.
pub fn load_folder(folder: &Path) -> Result<RobotModel, FolderError> {
    let name = folder
        .canonicalize()
        .map_err(io(folder))?
        .file_name()
        .and_then(|n| n.to_str())
        .map(str::to_owned)
        .ok_or_else(|| FolderError::Name(folder.to_owned()))?;
    let files = read_folder(folder)?;
    robot_model::load(&name, files).map_err(|e| FolderError::Model {
        folder: folder.to_owned(),
        source: Box::new(e),
    })
}

/// True when `dir` directly holds a URDF file (so it is a model folder).
fn holds_urdf(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|entries| {
        entries.flatten().any(|e| {
            let p = e.path();
            let urdf = p
                .extension()
                .is_some_and(|x| x.eq_ignore_ascii_case("urdf"));
            let in_urdf_dir = p.is_dir()
                && p.file_name().is_some_and(|n| n == "urdf")
                && std::fs::read_dir(&p).is_ok_and(|inner| {
                    inner.flatten().any(|f| {
                        f.path()
                            .extension()
                            .is_some_and(|x| x.eq_ignore_ascii_case("urdf"))
                    })
                });
            (p.is_file() && urdf) || in_urdf_dir
        })
    })
}

/// The model folders in `dir`: its sub-folders that hold a URDF (directly or in `urdf/`),
/// or `dir` itself when it is one.
///
/// # Errors
/// `dir` cannot be read.
pub fn model_folders(dir: &Path) -> Result<Vec<PathBuf>, FolderError> {
    if holds_urdf(dir) {
        return Ok(vec![dir.to_owned()]);
    }
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io(dir))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| {
            p.is_dir()
                && !p
                    .file_name()
                    .is_some_and(|n| n.to_string_lossy().starts_with('.'))
                && holds_urdf(p)
        })
        .collect();
    out.sort();
    Ok(out)
}

/// The models a node knows: the built-in kinds and those of its `--models` folders, by name.
#[derive(Debug, Default)]
pub struct Catalog {
    models: BTreeMap<String, (RobotModel, String)>,
}

impl Catalog {
    /// The built-in models only.
    #[must_use]
    pub fn built_in() -> Self {
        let mut c = Self::default();
        for kind in RobotKind::ALL {
            c.models.insert(
                kind.as_str().to_owned(),
                (kind.model().clone(), "built-in".to_owned()),
            );
        }
        c
    }

    /// The built-in models and every model folder in each of `dirs` ([`model_folders`]).
    ///
    /// # Errors
    /// The first folder that cannot be read or loaded, or a name given twice with different
    /// files (the same files twice are one model).
    pub fn with_dirs(dirs: &[PathBuf]) -> Result<Self, FolderError> {
        let mut c = Self::built_in();
        for dir in dirs {
            for folder in model_folders(dir)? {
                let model = load_folder(&folder)?;
                c.add(model, folder.display().to_string())?;
            }
        }
        Ok(c)
    }

    /// Adds a model found at `origin`.
    ///
    /// # Errors
    /// A model of that name with other files is already here.
    pub fn add(&mut self, model: RobotModel, origin: String) -> Result<(), FolderError> {
        if let Some((have, first)) = self.models.get(&model.name) {
            if have.hash == model.hash {
                return Ok(());
            }
            return Err(FolderError::Conflict {
                name: model.name.clone(),
                first: first.clone(),
                second: origin,
            });
        }
        tracing::info!(model = %model.name, hash = %model.hash, %origin, "robot model loaded");
        self.models.insert(model.name.clone(), (model, origin));
        Ok(())
    }

    /// Makes every model of the catalog a robot kind of this process
    /// ([`RobotKind::register`]).
    ///
    /// # Errors
    /// A model whose name this process knows with other files, or too many models.
    pub fn register_all(&self) -> Result<Vec<RobotKind>, FolderError> {
        self.models
            .values()
            .map(|(m, origin)| {
                RobotKind::register(m.clone()).map_err(|source| FolderError::Register {
                    folder: origin.clone(),
                    source,
                })
            })
            .collect()
    }

    /// The model named `name`.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<&RobotModel> {
        self.models.get(name).map(|(m, _)| m)
    }

    /// Every model's name, in order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.models.keys().map(String::as_str)
    }

    /// Every model, by name.
    pub fn iter(&self) -> impl Iterator<Item = &RobotModel> {
        self.models.values().map(|(m, _)| m)
    }
}

/// Loads every model folder of `dirs` (`--models`) and registers each as a robot kind of
/// this process, beside the built-in ones; returns the catalog.
///
/// # Errors
/// A folder that cannot be read or loaded, a name given twice with different files, or a
/// name this process already knows with other files.
pub fn register_dirs(dirs: &[PathBuf]) -> Result<Catalog, FolderError> {
    let catalog = Catalog::with_dirs(dirs)?;
    catalog.register_all()?;
    Ok(catalog)
}

/// The robot kind named `name` (a built-in kind or a registered model), or an error that
/// lists the known ones and says where models come from.
///
/// # Errors
/// No kind of that name is known.
pub fn kind_named(name: &str) -> Result<RobotKind, String> {
    name.parse::<RobotKind>().map_err(|e| {
        format!("{e} (a model folder's name needs --models <dir> holding that folder)")
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use protocol::robot_model::ModelFamily;

    fn repo() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots")
    }

    /// The vendor folders, as the wheel ships them: the Panda with a manifest, the UR10 bare.
    #[test]
    fn the_vendor_folders_load() {
        let panda = load_folder(&repo().join("panda")).unwrap();
        assert_eq!(panda.name, "panda");
        assert_eq!(panda.family, ModelFamily::SerialArm);
        assert_eq!(panda.joints.len(), 7);
        assert_eq!(panda.base, "panda_link0");
        assert_eq!(panda.flange.as_deref(), Some("panda_link8"));
        assert_eq!(panda.tool.as_deref(), Some("panda_hand_tcp"));
        assert!((panda.joints[3].upper - -0.0698).abs() < 1e-9);
        assert!((panda.joints[0].max_acceleration - 15.0).abs() < 1e-12);
        let g = panda.gripper.as_ref().unwrap();
        assert_eq!(g.joint.as_deref(), Some("panda_finger_joint1"));
        assert!((g.stroke_mm - 80.0).abs() < 1e-9, "{}", g.stroke_mm);
        // Every visual (COLLADA) and collision (STL) mesh resolved inside the folder.
        assert_eq!(
            panda.meshes.len(),
            19,
            "ten links, the fingers sharing one mesh pair"
        );
        assert!(panda
            .meshes
            .values()
            .all(|p| p.starts_with("meshes/visual/") || p.starts_with("meshes/collision/")));

        let ur10 = load_folder(&repo().join("ur10")).unwrap();
        assert!(!ur10.files.contains(robot_model::MANIFEST_FILE));
        assert_eq!(ur10.family, ModelFamily::SerialArm);
        assert_eq!(ur10.base, "world");
        assert_eq!(ur10.flange.as_deref(), Some("wrist_3_link"));
        let names: Vec<&str> = ur10.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "shoulder_pan_joint",
                "shoulder_lift_joint",
                "elbow_joint",
                "wrist_1_joint",
                "wrist_2_joint",
                "wrist_3_joint"
            ]
        );
        assert!(ur10.gripper.is_none());
        assert_eq!(ur10.meshes.len(), 14);
    }

    #[test]
    fn the_built_in_folders_on_disk_are_the_embedded_ones() {
        for kind in RobotKind::ALL {
            let m = load_folder(&repo().join(kind.as_str())).unwrap();
            assert_eq!(m.hash, kind.model().hash, "{kind}");
        }
    }

    #[test]
    fn a_catalog_takes_a_folder_of_folders_and_refuses_a_conflict() {
        let c = Catalog::with_dirs(&[repo()]).unwrap();
        let names: Vec<&str> = c.names().collect();
        for n in ["jackal", "jetcobot", "panda", "ur10", "ur5", "wiring7"] {
            assert!(names.contains(&n), "{names:?}");
        }
        let dir = std::env::temp_dir().join(format!("robot-models-{}", std::process::id()));
        let other = dir.join("jetcobot");
        std::fs::create_dir_all(&other).unwrap();
        std::fs::copy(
            repo().join("jetcobot/jetcobot.urdf"),
            other.join("jetcobot.urdf"),
        )
        .unwrap();
        let err = Catalog::with_dirs(std::slice::from_ref(&dir)).unwrap_err();
        assert!(
            matches!(&err, FolderError::Conflict { name, .. } if name == "jetcobot"),
            "{err}"
        );
        // A broken folder names its file, element and field.
        let broken = dir.join("broken");
        std::fs::create_dir_all(&broken).unwrap();
        std::fs::write(
            broken.join("b.urdf"),
            "<robot name=\"b\"><link name=\"a\"/><link name=\"c\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"c\"/><limit lower=\"1\" upper=\"-1\" velocity=\"1\" effort=\"1\"/></joint></robot>",
        )
        .unwrap();
        let err = load_folder(&broken).unwrap_err().to_string();
        assert!(
            err.contains(
                "model `broken`: b.urdf: joint `j`: limit.lower: lower 1 is not below upper -1"
            ),
            "{err}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn links_out_of_the_folder_are_refused() {
        let dir = std::env::temp_dir().join(format!("robot-models-link-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("a.urdf"),
            "<robot name=\"a\"><link name=\"a\"/></robot>",
        )
        .unwrap();
        std::os::unix::fs::symlink("/etc/hostname", dir.join("leak.stl")).unwrap();
        assert!(matches!(
            read_folder(&dir),
            Err(FolderError::LinkOutside(_))
        ));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
