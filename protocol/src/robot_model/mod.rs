//! Robot models as data: a folder holding a vendor's URDF, its meshes and an optional
//! `model.toml` ([`manifest::ModelManifest`]). The model's name is the folder's name.
//!
//! This module does no I/O: [`load`] takes the folder's files in memory
//! ([`files::ModelFiles`]); reading folders from disk and serving them over Zenoh is the
//! `robot-models` crate's job.

pub mod files;
mod load;
pub mod manifest;
#[cfg(test)]
mod tests;

use std::collections::BTreeMap;

pub use files::{FilesError, ModelFiles};
pub use load::{
    is_model_name, load, DEFAULT_ACCELERATION_PER_VELOCITY_PER_S, DEFAULT_GRIPPER_MAX_CURRENT_MA,
    DEFAULT_RATE_HZ, MESH_EXTENSIONS,
};
pub use manifest::{ModelFamily, ModelManifest, MANIFEST_FILE};

use crate::robots::{
    DhTable, GripperSpec, JointSpec, MobileBaseSpec, RailSpec, RobotDescription, RobotKind,
    ServoModel,
};

/// The media type of a mesh file by its extension (`model/stl`, `model/obj`,
/// `model/vnd.collada+xml`), as the web page and Foxglove's model primitives take it.
#[must_use]
pub fn mesh_media_type(path: &str) -> &'static str {
    match path
        .rsplit_once('.')
        .map(|(_, x)| x.to_ascii_lowercase())
        .as_deref()
    {
        Some("obj") => "model/obj",
        Some("dae") => "model/vnd.collada+xml",
        _ => "model/stl",
    }
}

/// A checked robot model: everything the loader read and inferred, and the folder's files.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotModel {
    /// The model's name (its folder's name).
    pub name: String,
    /// The folder's hash ([`ModelFiles::hash`]).
    pub hash: String,
    /// Human title.
    pub title: String,
    /// Where the model comes from.
    pub source: String,
    /// The URDF's path in the folder.
    pub urdf_path: String,
    /// The URDF's text.
    pub urdf: String,
    /// What kind of machine it is.
    pub family: ModelFamily,
    /// The base link.
    pub base: String,
    /// The flange link (arms).
    pub flange: Option<String>,
    /// The tool centre point link (arms).
    pub tool: Option<String>,
    /// Telemetry rate, Hz.
    pub rate_hz: f64,
    /// The joints on the wire, in order, in SI units.
    pub joints: Vec<JointSpec>,
    /// The gripper.
    pub gripper: Option<GripperSpec>,
    /// The rail of an arm on a linear axis.
    pub rail: Option<RailSpec>,
    /// The arm's D-H table, when the manifest gives one.
    pub dh: Option<DhTable>,
    /// The differential-drive base.
    pub mobile_base: Option<MobileBaseSpec>,
    /// Each wire joint's emulated servo response.
    pub servo: Vec<ServoModel>,
    /// Hand-made collision spheres.
    pub spheres: Vec<manifest::SphereManifest>,
    /// Each mesh filename the URDF writes, resolved to its path in the folder.
    pub meshes: BTreeMap<String, String>,
    /// The manifest as written.
    pub manifest: ModelManifest,
    /// The folder's files.
    pub files: ModelFiles,
}

impl RobotModel {
    /// The bytes of the mesh a URDF `filename` names.
    #[must_use]
    pub fn mesh(&self, filename: &str) -> Option<&[u8]> {
        self.files.get(self.meshes.get(filename)?)
    }

    /// The robot description of this model for `kind`.
    #[must_use]
    pub fn description(&self, kind: RobotKind) -> RobotDescription {
        RobotDescription {
            kind,
            title: self.title.clone(),
            source: self.source.clone(),
            joints: self.joints.clone(),
            rail: self.rail.clone(),
            dh: self.dh.clone(),
            gripper: self.gripper.clone(),
            mobile_base: self.mobile_base.clone(),
        }
    }
}

/// A model folder that cannot be used: where (model, file, element, field) and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("model `{model}`: {file}: {element}: {field}: {problem}")]
pub struct ModelError {
    /// The model (folder) name.
    pub model: String,
    /// The file in the folder (`model.toml`, the URDF's path), or `(folder)`.
    pub file: String,
    /// The element: ``joint `j3` ``, ``link `l2` collision``, a manifest table, `(top)`.
    pub element: String,
    /// The field: `limit.lower`, `geometry.mesh.filename`, a manifest key.
    pub field: String,
    /// What is wrong.
    pub problem: ModelProblem,
}

/// What is wrong with a model folder.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelProblem {
    /// The folder's name cannot name a model.
    #[error(
        "`{0}` is not a model name (1-64 of a-z, 0-9, - and _, starting with a letter or digit)"
    )]
    BadName(String),
    /// A file does not parse.
    #[error("{0}")]
    Parse(String),
    /// The folder has no URDF.
    #[error("the folder has no *.urdf file")]
    NoUrdf,
    /// Several URDFs and no `urdf` in the manifest.
    #[error("the folder has several URDFs ({0:?}): name one with `urdf = ...` in model.toml")]
    SeveralUrdfs(Vec<String>),
    /// A file the manifest names is not there.
    #[error("`{0}` is not in the folder")]
    MissingFile(String),
    /// A link that does not exist.
    #[error("no link `{0}` in the URDF")]
    UnknownLink(String),
    /// A joint that does not exist (or is not one the model moves).
    #[error("no joint `{0}` among the model's moving joints")]
    UnknownJoint(String),
    /// Two links or joints of one name.
    #[error("`{0}` is named twice")]
    Duplicate(String),
    /// A kinematic loop.
    #[error("a loop: {0}")]
    Loop(String),
    /// Several root links.
    #[error("not a tree: several root links {0:?}")]
    NotATree(Vec<String>),
    /// No serial chain where one is needed.
    #[error("no serial chain: {0}")]
    NoChain(String),
    /// A joint type Twinmesh does not handle.
    #[error("joint type we do not handle: {0}")]
    UnsupportedJoint(String),
    /// A mesh file that is not in the folder.
    #[error("mesh `{0}` is not in the folder")]
    MissingMesh(String),
    /// A mesh format other than STL, OBJ and COLLADA.
    #[error("mesh `{0}`: only .stl, .obj and .dae meshes are read")]
    UnsupportedMesh(String),
    /// A mesh path leaving the folder.
    #[error("mesh `{0}` points outside the model folder")]
    MeshOutsideFolder(String),
    /// A number or value out of range.
    #[error("{0}")]
    BadValue(String),
}
