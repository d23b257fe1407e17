//! Robot models over the mesh: the index a node serves for each model it runs
//! (`robots/<model>/index`); the files themselves are served raw on
//! `robots/<model>/files/<path>`.

use serde::{Deserialize, Serialize};

use crate::codec::Document;

/// What a model folder holds, as a node serving it says.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct RobotModelIndex {
    /// The model's name (its folder's name).
    pub name: String,
    /// The folder's hash (`sha256:<hex>` over every file, `protocol::robot_model::ModelFiles::hash`).
    pub hash: String,
    /// Every file, in path order.
    pub files: Vec<ModelFileEntry>,
}

/// One file of a served model folder.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ModelFileEntry {
    /// Path inside the folder (`/`-separated).
    pub path: String,
    /// Size, bytes.
    pub bytes: u64,
}

impl Document for RobotModelIndex {
    const SCHEMA: &'static str = "twinmesh.robot_model_index";
    const VERSION: u32 = 1;
}
