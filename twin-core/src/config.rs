//! Configuration of a twin-core process.

use meshlink::ZenohArgs;

/// Everything a twin-core process needs.
#[derive(Debug, Clone)]
pub struct TwinConfig {
    /// Instance id, the `<instance>` of `twin/@core/<instance>/stats`.
    pub instance: String,
    /// Zenoh flags.
    pub zenoh: ZenohArgs,
}

impl TwinConfig {
    /// A configuration with the given Zenoh flags and the instance id `twin-core`.
    #[must_use]
    pub fn new(zenoh: ZenohArgs) -> Self {
        Self {
            instance: "twin-core".into(),
            zenoh,
        }
    }

    /// Checks the configuration.
    pub fn validate(&self) -> Result<(), String> {
        protocol::keys::validate_robot_id(&self.instance).map_err(|e| {
            format!(
                "--instance: {}",
                e.to_string().replace("robot id", "instance id")
            )
        })
    }
}
