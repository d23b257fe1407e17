//! Robot ids as ROS 2 namespaces.
//!
//! A Twinmesh robot id is letters, digits, `-` and `_` (`protocol::keys::validate_robot_id`);
//! a ROS 2 name token is letters, digits and `_`, does not start with a digit and holds no
//! `__`. The gateway turns every `-` into `_` and refuses what is still not a token:
//! `jetcobot-1` -> `/jetcobot_1`, `ur5-cell-2` -> `/ur5_cell_2`; `1-arm` (a leading digit)
//! and `a--b` (`a__b`) are refused. Two ids that map to one namespace (`arm-1` and `arm_1`)
//! are refused as well: the second one does not appear in ROS 2, with an error naming both.

use std::collections::BTreeMap;

/// Why a robot has no ROS 2 namespace.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum NameError {
    /// Not a Twinmesh robot id at all.
    #[error("`{0}` is not a robot id: {1}")]
    NotARobotId(String, String),
    /// The id starts with a digit, which a ROS 2 name may not.
    #[error("robot `{0}` has no ROS 2 namespace: a ROS 2 name must not start with a digit")]
    LeadingDigit(String),
    /// The id maps to a name with `__`, reserved in ROS 2.
    #[error(
        "robot `{robot}` has no ROS 2 namespace: `{namespace}` holds `__`, which ROS 2 reserves"
    )]
    DoubleUnderscore {
        /// The robot.
        robot: String,
        /// What it would map to.
        namespace: String,
    },
    /// Two robots map to one namespace.
    #[error("robots `{first}` and `{second}` both map to the ROS 2 namespace `/{namespace}`; `{second}` is not bridged (rename one of them)")]
    Collision {
        /// The robot that has the namespace.
        first: String,
        /// The robot refused.
        second: String,
        /// The namespace (without the leading `/`).
        namespace: String,
    },
}

/// The ROS 2 namespace token of `robot` (without the leading `/`).
///
/// # Errors
/// When `robot` is not a robot id or its mapping is not a ROS 2 name token.
pub fn namespace(robot: &str) -> Result<String, NameError> {
    protocol::keys::validate_robot_id(robot)
        .map_err(|e| NameError::NotARobotId(robot.to_owned(), e.to_string()))?;
    if robot.starts_with(|c: char| c.is_ascii_digit()) {
        return Err(NameError::LeadingDigit(robot.to_owned()));
    }
    let ns = robot.replace('-', "_");
    if ns.contains("__") {
        return Err(NameError::DoubleUnderscore {
            robot: robot.to_owned(),
            namespace: ns,
        });
    }
    Ok(ns)
}

/// The namespaces given out so far: each robot keeps the one it got first.
#[derive(Debug, Clone, Default)]
pub struct Namespaces {
    by_namespace: BTreeMap<String, String>,
}

impl Namespaces {
    /// The namespace of `robot`, given to it now if it is new.
    ///
    /// # Errors
    /// [`namespace`]'s errors, and [`NameError::Collision`] when another robot has it.
    pub fn claim(&mut self, robot: &str) -> Result<String, NameError> {
        let ns = namespace(robot)?;
        match self.by_namespace.get(&ns) {
            Some(first) if first != robot => Err(NameError::Collision {
                first: first.clone(),
                second: robot.to_owned(),
                namespace: ns,
            }),
            Some(_) => Ok(ns),
            None => {
                self.by_namespace.insert(ns.clone(), robot.to_owned());
                Ok(ns)
            }
        }
    }

    /// Frees the namespace of a robot that left.
    pub fn release(&mut self, robot: &str) {
        self.by_namespace.retain(|_, r| r != robot);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn robot_ids_map_to_namespace_tokens() {
        assert_eq!(namespace("jetcobot-1").as_deref(), Ok("jetcobot_1"));
        assert_eq!(namespace("ur5-cell-2").as_deref(), Ok("ur5_cell_2"));
        assert_eq!(namespace("jackal_7").as_deref(), Ok("jackal_7"));
        assert_eq!(
            namespace("1-arm"),
            Err(NameError::LeadingDigit("1-arm".into()))
        );
        assert!(matches!(
            namespace("a--b"),
            Err(NameError::DoubleUnderscore { .. })
        ));
        assert!(matches!(namespace("a b"), Err(NameError::NotARobotId(..))));
        assert!(matches!(namespace(""), Err(NameError::NotARobotId(..))));
    }

    #[test]
    fn two_ids_for_one_namespace_are_refused_with_both_names() {
        let mut n = Namespaces::default();
        assert_eq!(n.claim("arm-1").as_deref(), Ok("arm_1"));
        assert_eq!(
            n.claim("arm-1").as_deref(),
            Ok("arm_1"),
            "claiming again is fine"
        );
        let e = n.claim("arm_1").unwrap_err();
        assert_eq!(
            e.to_string(),
            "robots `arm-1` and `arm_1` both map to the ROS 2 namespace `/arm_1`; `arm_1` is not bridged (rename one of them)"
        );
        n.release("arm-1");
        assert_eq!(n.claim("arm_1").as_deref(), Ok("arm_1"));
    }
}
