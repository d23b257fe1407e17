//! Bridges to real devices (`edge-agent --source modbus|opcua`), to ROS 2 robots
//! (`edge-agent --source ros2`, [`ros2`]) and the wiring robot's
//! emulated PLC: the mapping file that says where each telemetry field and command lives on
//! the device, the protocol clients and servers, and the device loop.

pub mod mapping;
pub mod modbus;
pub mod opcua;
pub mod opcua_server;
pub mod plc;
pub mod ros2;
pub mod run;
pub mod sample;
pub mod values;

/// Runs `make` (which builds an OPC UA client or server with `pki_dir(dir)` and
/// `create_sample_keypair(true)`) holding an exclusive lock on `<dir>.lock`: processes
/// starting at once on a fresh machine would otherwise write the self-signed certificate and
/// its private key over each other (a certificate of one and the key of another). Without a
/// lock file (an unwritable temp directory) it runs unlocked.
pub(crate) fn with_pki_lock<T>(dir: &std::path::Path, make: impl FnOnce() -> T) -> T {
    let lock = std::fs::OpenOptions::new()
        .create(true)
        .truncate(false)
        .write(true)
        .open(dir.with_extension("lock"));
    let _guard = match lock {
        Ok(f) => match f.lock() {
            Ok(()) => Some(f),
            Err(e) => {
                tracing::warn!("locking {}: {e}", dir.display());
                None
            }
        },
        Err(e) => {
            tracing::warn!("opening the lock of {}: {e}", dir.display());
            None
        }
    };
    // The lock is released when the file is closed (`_guard` dropped after `make`).
    make()
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    use std::sync::Arc;

    #[test]
    fn makers_under_one_pki_lock_never_overlap() {
        let dir = std::env::temp_dir().join(format!("twinmesh-pki-lock-{}", std::process::id()));
        let inside = Arc::new(AtomicUsize::new(0));
        let overlapped = Arc::new(AtomicBool::new(false));
        let threads: Vec<_> = (0..4)
            .map(|_| {
                let (dir, inside, overlapped) =
                    (dir.clone(), Arc::clone(&inside), Arc::clone(&overlapped));
                std::thread::spawn(move || {
                    super::with_pki_lock(&dir, || {
                        if inside.fetch_add(1, Ordering::SeqCst) > 0 {
                            overlapped.store(true, Ordering::SeqCst);
                        }
                        std::thread::sleep(std::time::Duration::from_millis(50));
                        inside.fetch_sub(1, Ordering::SeqCst);
                    });
                })
            })
            .collect();
        for t in threads {
            t.join().unwrap();
        }
        let _ = std::fs::remove_file(dir.with_extension("lock"));
        assert!(!overlapped.load(Ordering::SeqCst));
    }
}
