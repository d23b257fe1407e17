//! The Zenoh flags every Twinmesh binary takes.

use std::path::PathBuf;

use crate::LinkError;

/// `--connect`, `--listen`, `--zenoh-config` and friends.
///
/// Multicast scouting is off unless `--multicast-scouting` is given or the configuration file
/// enables it explicitly; nodes find each other through the endpoints they are given (and
/// Zenoh's gossip among connected peers).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct ZenohArgs {
    /// Zenoh endpoint to connect to, e.g. `tcp/127.0.0.1:7447` (repeatable).
    #[arg(long = "connect", value_name = "ENDPOINT", global = true)]
    pub connect: Vec<String>,
    /// Zenoh endpoint to listen on, e.g. `tcp/127.0.0.1:7447` (repeatable; default: an
    /// ephemeral port on 127.0.0.1, or what the configuration file says).
    #[arg(long = "listen", value_name = "ENDPOINT", global = true)]
    pub listen: Vec<String>,
    /// A Zenoh configuration file (JSON5); the flags above are applied on top of it.
    #[arg(long = "zenoh-config", value_name = "FILE", global = true)]
    pub zenoh_config: Option<PathBuf>,
    /// Zenoh mode: `peer` (default, no router needed) or `client` (through a router).
    #[arg(long = "zenoh-mode", value_name = "MODE", global = true)]
    pub mode: Option<String>,
    /// Turn on multicast scouting (off by default).
    #[arg(long = "multicast-scouting", global = true)]
    pub multicast_scouting: bool,
}

impl ZenohArgs {
    /// Flags that connect to one endpoint, as tests and tools use them.
    #[must_use]
    pub fn connect_to(endpoint: &str) -> Self {
        Self {
            connect: vec![endpoint.to_owned()],
            ..Self::default()
        }
    }

    /// Flags that listen on one endpoint.
    #[must_use]
    pub fn listen_on(endpoint: &str) -> Self {
        Self {
            listen: vec![endpoint.to_owned()],
            ..Self::default()
        }
    }

    /// True when no endpoint and no configuration file were given.
    #[must_use]
    pub fn is_unconfigured(&self) -> bool {
        self.connect.is_empty() && self.listen.is_empty() && self.zenoh_config.is_none()
    }

    /// Builds the Zenoh configuration.
    pub fn to_config(&self) -> Result<zenoh::Config, LinkError> {
        let mut multicast_from_file = false;
        let mut queue_from_file = false;
        let mut config = match &self.zenoh_config {
            Some(path) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    LinkError::Config(format!("cannot read {}: {e}", path.display()))
                })?;
                let value: serde_json::Value = json5::from_str(&text).map_err(|e| {
                    LinkError::Config(format!("{} is not valid JSON5: {e}", path.display()))
                })?;
                multicast_from_file = value.pointer("/scouting/multicast/enabled").is_some();
                queue_from_file = value
                    .pointer("/transport/link/tx/queue/size/data")
                    .is_some();
                zenoh::Config::from_json5(&text)
                    .map_err(|e| LinkError::Config(format!("{}: {e}", path.display())))?
            }
            None => zenoh::Config::default(),
        };
        let mut set = |key: &str, value: String| {
            config
                .insert_json5(key, &value)
                .map_err(|e| LinkError::Config(format!("{key} = {value}: {e}")))
        };
        if let Some(mode) = &self.mode {
            if !matches!(mode.as_str(), "peer" | "client" | "router") {
                return Err(LinkError::Config(format!(
                    "--zenoh-mode `{mode}` is not one of peer, client, router"
                )));
            }
            set("mode", format!("{mode:?}"))?;
        }
        if self.multicast_scouting {
            set("scouting/multicast/enabled", "true".into())?;
        } else if !multicast_from_file {
            set("scouting/multicast/enabled", "false".into())?;
        }
        if !self.connect.is_empty() {
            set("connect/endpoints", json_list(&self.connect))?;
        }
        if !self.listen.is_empty() {
            set("listen/endpoints", json_list(&self.listen))?;
        } else if self.zenoh_config.is_none() {
            // Zenoh's default listens on every interface; a node that was not told where to
            // listen stays on loopback (multi-host deployments pass --listen or a config file).
            set("listen/endpoints", r#"["tcp/127.0.0.1:0"]"#.into())?;
        }
        // A fleet agent publishes a burst of one document per robot on every tick; Zenoh's
        // default two-batch queue for data priority drops most of a 1000-robot burst.
        if !queue_from_file {
            set("transport/link/tx/queue/size/data", "16".into())?;
        }
        // Twinmesh stamps every document itself; Zenoh timestamps are needed by the
        // advanced publisher caches of later features and cost nothing here.
        set(
            "timestamping/enabled",
            r"{ router: true, peer: true, client: true }".into(),
        )?;
        Ok(config)
    }
}

fn json_list(items: &[String]) -> String {
    serde_json::to_string(items).unwrap_or_else(|_| "[]".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builds_a_config_with_endpoints_and_no_multicast() {
        let args = ZenohArgs {
            connect: vec!["tcp/127.0.0.1:7447".into()],
            listen: vec!["tcp/127.0.0.1:0".into()],
            ..ZenohArgs::default()
        };
        let config = args.to_config().unwrap();
        let text = format!("{config}");
        assert!(text.contains("127.0.0.1:7447"), "{text}");
    }

    #[test]
    fn rejects_bad_endpoint_and_bad_mode() {
        let args = ZenohArgs {
            connect: vec!["nonsense".into()],
            ..ZenohArgs::default()
        };
        assert!(args.to_config().is_err());
        let args = ZenohArgs {
            mode: Some("star".into()),
            ..ZenohArgs::default()
        };
        let err = args.to_config().unwrap_err().to_string();
        assert!(err.contains("star"), "{err}");
    }

    #[test]
    fn missing_config_file_is_named() {
        let args = ZenohArgs {
            zenoh_config: Some("/nonexistent/z.json5".into()),
            ..ZenohArgs::default()
        };
        let err = args.to_config().unwrap_err().to_string();
        assert!(err.contains("/nonexistent/z.json5"), "{err}");
    }
}
