//! The web HMI over TLS (`--http-tls-cert`, `--http-tls-key`: PEM files, e.g. the deploy
//! certificates of `deploy/certs.sh`). Each connection's handshake runs in the connection's
//! own task (a slow or broken client holds up nobody else) and gives up after the listeners'
//! header timeout ([`crate::limits::ListenerLimits::header_timeout`]).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use tokio_rustls::rustls::pki_types::pem::PemObject;
use tokio_rustls::rustls::pki_types::{CertificateDer, PrivateKeyDer};
use tokio_rustls::rustls::ServerConfig;

/// The certificate chain and key the HMI serves TLS with.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TlsFiles {
    /// The certificate chain (PEM).
    pub cert: PathBuf,
    /// Its private key (PEM: PKCS#8, PKCS#1 or SEC1).
    pub key: PathBuf,
}

/// The server configuration of `files`.
///
/// # Errors
/// A file cannot be read, holds no certificate or key, or the key does not fit the
/// certificate; the message names the file.
pub fn server_config(files: &TlsFiles) -> Result<Arc<ServerConfig>, String> {
    let name = |p: &Path| p.display().to_string();
    let certs: Vec<CertificateDer<'static>> = CertificateDer::pem_file_iter(&files.cert)
        .map_err(|e| format!("--http-tls-cert {}: {e}", name(&files.cert)))?
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--http-tls-cert {}: {e}", name(&files.cert)))?;
    if certs.is_empty() {
        return Err(format!(
            "--http-tls-cert {}: no certificate in it",
            name(&files.cert)
        ));
    }
    let key = PrivateKeyDer::from_pem_file(&files.key)
        .map_err(|e| format!("--http-tls-key {}: {e}", name(&files.key)))?;
    // ring, as Zenoh's TLS links use it in this build (rustls marks it deprecated for its lack
    // of post-quantum key exchange; aws-lc-rs would add a C and CMake build to every machine).
    #[allow(deprecated)]
    let provider = Arc::new(tokio_rustls::rustls::crypto::ring::default_provider());
    let mut config = ServerConfig::builder_with_provider(provider)
        .with_safe_default_protocol_versions()
        .map_err(|e| format!("TLS: {e}"))?
        .with_no_client_auth()
        .with_single_cert(certs, key)
        .map_err(|e| {
            format!(
                "--http-tls-cert {} and --http-tls-key {}: {e}",
                name(&files.cert),
                name(&files.key)
            )
        })?;
    config.alpn_protocols = vec![b"http/1.1".to_vec()];
    Ok(Arc::new(config))
}
