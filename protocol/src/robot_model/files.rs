//! The files of a model folder, in memory: relative paths and their bytes, and the folder's
//! hash. Reading a folder from disk is the job of a crate that does I/O (`robot-models`).

use std::collections::BTreeMap;

use sha2::{Digest, Sha256};

/// The most a model folder may hold, bytes (every file travels over the mesh).
pub const MAX_MODEL_BYTES: u64 = 256 << 20;

/// The most one file of a model folder may hold, bytes: one file is one Zenoh reply when a
/// twin fetches the model, so it stays under the codec's document limit.
pub const MAX_FILE_BYTES: u64 = crate::codec::MAX_DOCUMENT_BYTES as u64;

/// Why a path or a file cannot be part of a model folder.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FilesError {
    /// Absolute, with `..`, a backslash, an empty or hidden chunk.
    #[error("`{0}` is not a relative path inside the folder (no leading /, no .., no \\, no hidden files)")]
    BadPath(String),
    /// One file over [`MAX_FILE_BYTES`].
    #[error("`{path}` has {bytes} bytes, more than the {MAX_FILE_BYTES} a model file may have")]
    FileTooLarge {
        /// The file.
        path: String,
        /// Its size.
        bytes: u64,
    },
    /// The folder over [`MAX_MODEL_BYTES`].
    #[error("the folder holds more than the {MAX_MODEL_BYTES} bytes a model may have")]
    FolderTooLarge,
}

/// A model folder's files by relative path (`/`-separated), in path order.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ModelFiles {
    files: BTreeMap<String, Vec<u8>>,
    total: u64,
}

/// True when `path` is a relative path that stays inside its folder and names no hidden file.
#[must_use]
pub fn is_folder_path(path: &str) -> bool {
    !path.is_empty()
        && !path.contains('\\')
        && !path.contains('\0')
        && path
            .split('/')
            .all(|c| !c.is_empty() && !c.starts_with('.'))
}

impl ModelFiles {
    /// No files.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds (or replaces) a file.
    pub fn insert(&mut self, path: &str, bytes: Vec<u8>) -> Result<(), FilesError> {
        if !is_folder_path(path) {
            return Err(FilesError::BadPath(path.to_owned()));
        }
        let size = bytes.len() as u64;
        if size > MAX_FILE_BYTES {
            return Err(FilesError::FileTooLarge {
                path: path.to_owned(),
                bytes: size,
            });
        }
        let old = self.files.get(path).map_or(0, |b| b.len() as u64);
        let total = self.total - old + size;
        if total > MAX_MODEL_BYTES {
            return Err(FilesError::FolderTooLarge);
        }
        self.total = total;
        self.files.insert(path.to_owned(), bytes);
        Ok(())
    }

    /// The bytes of `path`.
    #[must_use]
    pub fn get(&self, path: &str) -> Option<&[u8]> {
        self.files.get(path).map(Vec::as_slice)
    }

    /// True when the folder has `path`.
    #[must_use]
    pub fn contains(&self, path: &str) -> bool {
        self.files.contains_key(path)
    }

    /// Every path, in order.
    pub fn paths(&self) -> impl Iterator<Item = &str> {
        self.files.keys().map(String::as_str)
    }

    /// Every file, in path order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &[u8])> {
        self.files.iter().map(|(p, b)| (p.as_str(), b.as_slice()))
    }

    /// How many files.
    #[must_use]
    pub fn len(&self) -> usize {
        self.files.len()
    }

    /// True with no files.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    /// The bytes of every file together.
    #[must_use]
    pub fn total_bytes(&self) -> u64 {
        self.total
    }

    /// The folder's hash, `sha256:<64 hex digits>`: SHA-256 over every file in path order,
    /// each as its path, a zero byte, its length (8 bytes, little-endian) and its bytes. Two
    /// folders with the same files have the same hash wherever they were read.
    #[must_use]
    pub fn hash(&self) -> String {
        let mut h = Sha256::new();
        for (path, bytes) in &self.files {
            h.update(path.as_bytes());
            h.update([0]);
            h.update((bytes.len() as u64).to_le_bytes());
            h.update(bytes);
        }
        let digest = h.finalize();
        digest.iter().fold(String::from("sha256:"), |mut out, b| {
            use std::fmt::Write;
            let _ = write!(out, "{b:02x}");
            out
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_stay_inside_the_folder() {
        for bad in [
            "",
            "/etc/passwd",
            "../x",
            "a/../b",
            "a\\b",
            ".git/config",
            "a//b",
            "a/.x",
        ] {
            assert!(!is_folder_path(bad), "{bad}");
        }
        for good in ["model.toml", "urdf/panda.urdf", "meshes/visual/link0.dae"] {
            assert!(is_folder_path(good), "{good}");
        }
    }

    #[test]
    fn the_hash_depends_on_names_and_bytes_only() {
        let mut a = ModelFiles::new();
        a.insert("b.stl", b"solid".to_vec()).unwrap();
        a.insert("a.urdf", b"<robot/>".to_vec()).unwrap();
        let mut b = ModelFiles::new();
        b.insert("a.urdf", b"<robot/>".to_vec()).unwrap();
        b.insert("b.stl", b"solid".to_vec()).unwrap();
        assert_eq!(a.hash(), b.hash());
        assert!(a.hash().starts_with("sha256:") && a.hash().len() == 71);
        b.insert("b.stl", b"solid!".to_vec()).unwrap();
        assert_ne!(a.hash(), b.hash());
        assert_eq!(b.total_bytes(), 8 + 6);
        // A file boundary moved is another folder.
        let mut c = ModelFiles::new();
        c.insert("a", b"bc".to_vec()).unwrap();
        let mut d = ModelFiles::new();
        d.insert("ab", b"c".to_vec()).unwrap();
        assert_ne!(c.hash(), d.hash());
    }

    #[test]
    fn sizes_are_bounded() {
        let mut f = ModelFiles::new();
        let too_big = vec![0u8; usize::try_from(MAX_FILE_BYTES).unwrap() + 1];
        assert!(matches!(
            f.insert("x.stl", too_big),
            Err(FilesError::FileTooLarge { .. })
        ));
        assert!(f.is_empty());
    }
}
