//! The one codec entry point: [`encode`] and [`decode`].
//!
//! Every document on the wire is a JSON object (`application/json`) that carries its schema
//! name and version next to its own fields:
//!
//! ```json
//! {"schema":"twinmesh.joint_state","version":1,"header":{...},"names":[...],...}
//! ```
//!
//! [`decode`] checks, in this order, that the bytes are a JSON object, that the schema name is
//! the one the caller expects, that the version is the one this build speaks, that the fields
//! parse, and finally the document's own invariants ([`Document::validate`]). Each failure is
//! its own [`DecodeError`] variant so a node can count rejections by reason.

use std::borrow::Cow;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

/// The Zenoh encoding every Twinmesh payload is declared with.
pub const JSON_ENCODING: &str = "application/json";

/// A document type that travels on a Twinmesh key.
pub trait Document: Serialize + DeserializeOwned {
    /// Schema name, written in the `schema` field, e.g. `twinmesh.joint_state`.
    const SCHEMA: &'static str;
    /// Schema version this build writes and accepts.
    const VERSION: u32;

    /// Checks invariants that serde cannot express (array lengths, ranges, finiteness).
    ///
    /// # Errors
    /// A human-readable description of the first violated invariant.
    fn validate(&self) -> Result<(), String> {
        Ok(())
    }
}

/// The largest document [`decode`] accepts, bytes (4 MiB). The largest Twinmesh documents
/// (planned trajectories, execution reports, models) are a few hundred KiB; anything bigger is
/// refused before it is parsed.
pub const MAX_DOCUMENT_BYTES: usize = 4 << 20;

/// Why bytes could not be turned into the expected document.
#[derive(Debug, thiserror::Error)]
pub enum DecodeError {
    /// Larger than [`MAX_DOCUMENT_BYTES`].
    #[error("payload of {size} bytes is larger than the {max} bytes a document may have")]
    TooLarge {
        /// The payload's size.
        size: usize,
        /// [`MAX_DOCUMENT_BYTES`].
        max: usize,
    },
    /// Not UTF-8 JSON, or not a JSON object.
    #[error("payload is not a JSON object: {0}")]
    NotJson(#[source] serde_json::Error),
    /// A JSON object without a `schema` or `version` field.
    #[error("document has no `schema`/`version` fields (expected schema `{expected}` version {version})")]
    MissingSchema {
        /// The schema the receiver expected.
        expected: &'static str,
        /// The version the receiver speaks.
        version: u32,
    },
    /// The document is of another type than the key carries.
    #[error("document has schema `{found}`, expected `{expected}`")]
    WrongSchema {
        /// The schema the receiver expected.
        expected: &'static str,
        /// The schema the document declared.
        found: String,
    },
    /// The document is of the right type but another schema version.
    #[error(
        "schema `{schema}` version {found} is not supported (this build speaks version {expected})"
    )]
    UnsupportedVersion {
        /// The schema name.
        schema: &'static str,
        /// The version this build speaks.
        expected: u32,
        /// The version the document declared.
        found: u32,
    },
    /// The fields do not match the schema.
    #[error("`{schema}` document does not match its schema: {source}")]
    Malformed {
        /// The schema name.
        schema: &'static str,
        /// What serde reported.
        #[source]
        source: serde_json::Error,
    },
    /// The fields parse but violate an invariant of the document.
    #[error("`{schema}` document is invalid: {reason}")]
    Invalid {
        /// The schema name.
        schema: &'static str,
        /// The violated invariant.
        reason: String,
    },
}

impl DecodeError {
    /// A short stable label for counting rejections by reason.
    #[must_use]
    pub fn reason(&self) -> &'static str {
        match self {
            Self::TooLarge { .. } => "too_large",
            Self::NotJson(_) => "not_json",
            Self::MissingSchema { .. } => "missing_schema",
            Self::WrongSchema { .. } => "wrong_schema",
            Self::UnsupportedVersion { .. } => "unsupported_version",
            Self::Malformed { .. } => "malformed",
            Self::Invalid { .. } => "invalid",
        }
    }
}

/// Serialisation failed (only possible for documents holding non-string map keys, which no
/// Twinmesh document does).
#[derive(Debug, thiserror::Error)]
#[error("cannot encode `{schema}` document: {source}")]
pub struct EncodeError {
    schema: &'static str,
    #[source]
    source: serde_json::Error,
}

#[derive(Serialize)]
struct Outgoing<'a, T> {
    schema: &'static str,
    version: u32,
    #[serde(flatten)]
    body: &'a T,
}

#[derive(Deserialize)]
struct Probe<'a> {
    #[serde(borrow, default)]
    schema: Option<Cow<'a, str>>,
    #[serde(default)]
    version: Option<u32>,
}

/// The schema name and version a JSON document declares, without decoding the rest (`None`
/// for bytes that are not a JSON object or declare neither).
#[must_use]
pub fn probe(bytes: &[u8]) -> Option<(String, Option<u32>)> {
    if bytes.len() > MAX_DOCUMENT_BYTES {
        return None;
    }
    let p: Probe<'_> = serde_json::from_slice(bytes).ok()?;
    p.schema.map(|s| (s.into_owned(), p.version))
}

/// Encodes a document as JSON with its schema name and version.
///
/// # Example
/// ```
/// use protocol::messages::command::{CommandHeader, EStop};
/// let doc = EStop { header: CommandHeader::now("twinctl"), engage: true, reason: "test".into() };
/// let bytes = protocol::encode(&doc).unwrap();
/// let text = std::str::from_utf8(&bytes).unwrap();
/// assert!(text.starts_with(r#"{"schema":"twinmesh.estop","version":1,"#));
/// let back: EStop = protocol::decode(&bytes).unwrap();
/// assert!(back.engage);
/// ```
pub fn encode<T: Document>(doc: &T) -> Result<Vec<u8>, EncodeError> {
    serde_json::to_vec(&Outgoing {
        schema: T::SCHEMA,
        version: T::VERSION,
        body: doc,
    })
    .map_err(|source| EncodeError {
        schema: T::SCHEMA,
        source,
    })
}

/// Decodes and checks a document of type `T`.
///
/// # Example
/// ```
/// use protocol::messages::command::EStop;
/// let err = protocol::decode::<EStop>(br#"{"schema":"twinmesh.estop","version":99}"#).unwrap_err();
/// assert_eq!(err.reason(), "unsupported_version");
/// ```
pub fn decode<T: Document>(bytes: &[u8]) -> Result<T, DecodeError> {
    if bytes.len() > MAX_DOCUMENT_BYTES {
        return Err(DecodeError::TooLarge {
            size: bytes.len(),
            max: MAX_DOCUMENT_BYTES,
        });
    }
    // Fast path: documents written by `encode` start with their schema and version, so one
    // parse suffices; documents from other writers (any key order) take the probe below.
    if let Some(version) = leading_version(bytes, T::SCHEMA) {
        if version != T::VERSION {
            return Err(DecodeError::UnsupportedVersion {
                schema: T::SCHEMA,
                expected: T::VERSION,
                found: version,
            });
        }
        return parse_body(bytes);
    }
    let probe: Probe<'_> = serde_json::from_slice(bytes).map_err(DecodeError::NotJson)?;
    let (Some(schema), Some(version)) = (probe.schema, probe.version) else {
        return Err(DecodeError::MissingSchema {
            expected: T::SCHEMA,
            version: T::VERSION,
        });
    };
    if schema != T::SCHEMA {
        return Err(DecodeError::WrongSchema {
            expected: T::SCHEMA,
            found: schema.into_owned(),
        });
    }
    if version != T::VERSION {
        return Err(DecodeError::UnsupportedVersion {
            schema: T::SCHEMA,
            expected: T::VERSION,
            found: version,
        });
    }
    parse_body(bytes)
}

fn parse_body<T: Document>(bytes: &[u8]) -> Result<T, DecodeError> {
    let doc: T = serde_json::from_slice(bytes).map_err(|source| {
        if source.is_syntax() || source.is_eof() {
            DecodeError::NotJson(source)
        } else {
            DecodeError::Malformed {
                schema: T::SCHEMA,
                source,
            }
        }
    })?;
    doc.validate().map_err(|reason| DecodeError::Invalid {
        schema: T::SCHEMA,
        reason,
    })?;
    Ok(doc)
}

/// The version of a document that starts exactly as [`encode`] writes `schema`'s documents:
/// `{"schema":"<schema>","version":<digits>,`.
fn leading_version(bytes: &[u8], schema: &str) -> Option<u32> {
    let rest = bytes
        .strip_prefix(br#"{"schema":""#)?
        .strip_prefix(schema.as_bytes())?
        .strip_prefix(br#"","version":"#)?;
    let digits = rest.iter().take_while(|b| b.is_ascii_digit()).count();
    if digits == 0 || !matches!(rest.get(digits), Some(b',' | b'}')) {
        return None;
    }
    std::str::from_utf8(&rest[..digits]).ok()?.parse().ok()
}

/// Checks that every value is finite; used by `validate` implementations.
pub(crate) fn check_finite(field: &str, values: &[f64]) -> Result<(), String> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(format!("{field}[{i}] is not a finite number")),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::messages::command::{CommandHeader, EStop};

    fn estop_bytes() -> Vec<u8> {
        encode(&EStop {
            header: CommandHeader::now("test"),
            engage: true,
            reason: "unit test".into(),
        })
        .unwrap()
    }

    #[test]
    fn other_key_orders_and_whitespace_decode_too() {
        let text = r#"{ "engage": true, "reason": "x", "version": 1,
            "header": {"issuer": "py", "stamp_ns": 5}, "schema": "twinmesh.estop" }"#;
        let doc: EStop = decode(text.as_bytes()).unwrap();
        assert_eq!(doc.header.issuer, "py");
        let truncated = &estop_bytes()[..30];
        assert_eq!(decode::<EStop>(truncated).unwrap_err().reason(), "not_json");
    }

    #[test]
    fn oversized_payloads_are_refused_before_parsing() {
        let mut big = br#"{"schema":"twinmesh.estop","version":1,"reason":""#.to_vec();
        big.resize(MAX_DOCUMENT_BYTES + 1, b'x');
        let err = decode::<EStop>(&big).unwrap_err();
        assert_eq!(err.reason(), "too_large");
        assert!(err
            .to_string()
            .contains(&(MAX_DOCUMENT_BYTES + 1).to_string()));
    }

    #[test]
    fn round_trip() {
        let back: EStop = decode(&estop_bytes()).unwrap();
        assert_eq!(back.reason, "unit test");
    }

    #[test]
    fn rejects_each_failure_with_its_own_reason() {
        assert_eq!(
            decode::<EStop>(b"not json").unwrap_err().reason(),
            "not_json"
        );
        assert_eq!(decode::<EStop>(b"[1,2]").unwrap_err().reason(), "not_json");
        assert_eq!(
            decode::<EStop>(b"{}").unwrap_err().reason(),
            "missing_schema"
        );
        assert_eq!(
            decode::<EStop>(br#"{"schema":"twinmesh.mode","version":1}"#)
                .unwrap_err()
                .reason(),
            "wrong_schema"
        );
        let v2 = String::from_utf8(estop_bytes())
            .unwrap()
            .replace(r#""version":1"#, r#""version":2"#);
        let err = decode::<EStop>(v2.as_bytes()).unwrap_err();
        assert_eq!(err.reason(), "unsupported_version");
        assert!(err.to_string().contains("version 2"), "{err}");
        assert_eq!(
            decode::<EStop>(br#"{"schema":"twinmesh.estop","version":1,"engage":"yes"}"#)
                .unwrap_err()
                .reason(),
            "malformed"
        );
    }
}
