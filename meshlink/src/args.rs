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
    #[arg(
        long = "zenoh-config",
        value_name = "FILE",
        global = true,
        env = "ZENOH_CONFIG"
    )]
    pub zenoh_config: Option<PathBuf>,
    /// Zenoh mode: `peer` (default, no router needed) or `client` (through a router).
    #[arg(
        long = "zenoh-mode",
        id = "zenoh_mode",
        value_name = "MODE",
        global = true
    )]
    pub mode: Option<ZenohMode>,
    /// Turn on multicast scouting (off by default).
    #[arg(long = "multicast-scouting", global = true)]
    pub multicast_scouting: bool,
    /// One Zenoh configuration value, as zenohd takes it: `KEY:VALUE` with the key's path and
    /// a JSON5 value, e.g. `--cfg 'transport/link/tx/lease:2000'` (repeatable; applied last,
    /// over the file and the flags above).
    #[arg(long = "cfg", value_name = "KEY:VALUE", global = true)]
    pub cfg: Vec<String>,
}

/// A clap value parser for a type of ours with a fixed set of names (robot kinds, streams,
/// modes, faults): clap lists `names` in `--help` and in its error for any other value, and
/// `parse` turns the one given into the value.
pub fn choices<T: Clone + Send + Sync + 'static>(
    names: impl IntoIterator<Item = &'static str>,
    parse: fn(&str) -> Result<T, String>,
) -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(names.into_iter().collect::<Vec<_>>())
        .try_map(move |s| parse(&s))
}

/// A Zenoh session's mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ZenohMode {
    /// A peer: talks to the peers it finds or is given; no router needed.
    Peer,
    /// A client of one router (or peer) that routes for it.
    Client,
    /// A router.
    Router,
}

impl ZenohMode {
    /// Zenoh's name of the mode.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            ZenohMode::Peer => "peer",
            ZenohMode::Client => "client",
            ZenohMode::Router => "router",
        }
    }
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
        self.connect.is_empty()
            && self.listen.is_empty()
            && self.zenoh_config.is_none()
            && self.cfg.is_empty()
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
        if let Some(mode) = self.mode {
            set("mode", format!("{:?}", mode.as_str()))?;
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
        for kv in &self.cfg {
            let Some((key, value)) = kv.split_once(':') else {
                return Err(LinkError::Config(format!(
                    "--cfg `{kv}`: expected KEY:VALUE, e.g. transport/link/tx/lease:2000"
                )));
            };
            config
                .insert_json5(key, value)
                .map_err(|e| LinkError::Config(format!("--cfg `{kv}`: {e}")))?;
        }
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

    #[derive(Debug, clap::Parser)]
    struct Cli {
        #[command(flatten)]
        zenoh: ZenohArgs,
    }

    fn parse(args: &[&str]) -> Result<ZenohArgs, String> {
        use clap::Parser;
        Cli::try_parse_from(std::iter::once("t").chain(args.iter().copied()))
            .map(|c| c.zenoh)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn rejects_bad_endpoint_and_bad_mode() {
        let args = ZenohArgs {
            connect: vec!["nonsense".into()],
            ..ZenohArgs::default()
        };
        assert!(args.to_config().is_err());
        // The modes are listed by clap.
        let err = parse(&["--zenoh-mode", "star"]).unwrap_err();
        assert!(
            err.contains("star") && err.contains("peer, client, router"),
            "{err}"
        );
        assert_eq!(
            parse(&["--zenoh-mode", "client"]).unwrap().mode,
            Some(ZenohMode::Client)
        );
    }

    #[test]
    fn cfg_values_apply_last_and_bad_ones_are_named() {
        let args = parse(&[
            "--connect",
            "tcp/127.0.0.1:7447",
            "--cfg",
            "transport/link/tx/lease:2345",
            "--cfg",
            "connect/endpoints:[\"tcp/127.0.0.1:9999\"]",
        ])
        .unwrap();
        let text = format!("{}", args.to_config().unwrap());
        assert!(
            text.contains("2345") && text.contains("127.0.0.1:9999"),
            "{text}"
        );
        assert!(!text.contains("127.0.0.1:7447"), "{text}");
        for bad in ["no-colon", "transport/link/tx/lease:\"x\"", "no/such/key:1"] {
            let err = parse(&["--cfg", bad])
                .unwrap()
                .to_config()
                .unwrap_err()
                .to_string();
            assert!(err.contains(bad), "{bad}: {err}");
        }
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
