//! [`RobotKind`]: a robot model by name. The four built-in kinds are always known; any other
//! model becomes a kind when it is registered ([`RobotKind::register`]), after which it is used
//! exactly like them (descriptions, URDF, meshes), for the life of the process.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use serde::{Deserialize, Serialize};

use super::RobotDescription;
use crate::robot_model::RobotModel;

/// The most models one process registers (the built-in ones included): a bound on what a
/// peer announcing models can make a twin keep.
pub const MAX_MODELS: usize = 1024;

/// A robot model, by name: the built-in kinds of the interface contract (`wiring7`,
/// `jackal`, `jetcobot`, `ur5`) and every model folder registered in this process. On the
/// wire it is the model's name.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RobotKind(u16);

/// A registered model and its description.
#[derive(Debug)]
pub(super) struct Entry {
    pub(super) model: RobotModel,
    pub(super) description: RobotDescription,
}

/// The registered models beyond the built-in ones, by index; written once each.
static SLOTS: [OnceLock<&'static Entry>; MAX_MODELS] = [const { OnceLock::new() }; MAX_MODELS];
/// How many slots are taken (the built-in ones included).
static COUNT: AtomicUsize = AtomicUsize::new(BUILT_IN_COUNT);
/// Serialises registrations.
static REGISTER: Mutex<()> = Mutex::new(());

const BUILT_IN_COUNT: usize = 4;

/// Why a model cannot be registered.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RegisterError {
    /// A model of that name with other files is registered.
    #[error("model `{name}` is already known with other files ({have}, not {offered})")]
    Conflict {
        /// The name.
        name: String,
        /// The hash of the registered one.
        have: String,
        /// The hash of the one offered.
        offered: String,
    },
    /// [`MAX_MODELS`] are registered.
    #[error("{MAX_MODELS} robot models are registered, no more are taken")]
    Full,
}

#[allow(non_upper_case_globals)] // the built-in kinds keep the names they had as variants
impl RobotKind {
    /// Seed 000: 6-axis arm on a 4.4 m linear rail with a servo-electric gripper (7 DOF).
    pub const Wiring7: RobotKind = RobotKind(0);
    /// Seed 001: Clearpath Jackal class 4-wheel differential drive.
    pub const Jackal: RobotKind = RobotKind(1);
    /// Seed 002: `JetCobot` (myCobot 280 class) 6-axis cobot.
    pub const Jetcobot: RobotKind = RobotKind(2);
    /// Universal Robots UR5: 6-axis industrial arm, the published standard D-H.
    pub const Ur5: RobotKind = RobotKind(3);

    /// The built-in kinds.
    pub const ALL: [RobotKind; BUILT_IN_COUNT] = [
        RobotKind::Wiring7,
        RobotKind::Jackal,
        RobotKind::Jetcobot,
        RobotKind::Ur5,
    ];

    /// The kind's index: the built-in kinds are 0..4 in [`Self::ALL`]'s order, registered
    /// models follow in the order they were registered.
    #[must_use]
    pub fn index(self) -> usize {
        usize::from(self.0)
    }

    /// True for the four built-in kinds.
    #[must_use]
    pub fn is_built_in(self) -> bool {
        self.index() < BUILT_IN_COUNT
    }

    fn entry(self) -> &'static Entry {
        if self.is_built_in() {
            &super::BUILT_IN[self.index()]
        } else {
            // A kind exists only once its slot is written (register returns it after).
            match SLOTS[self.index()].get() {
                Some(e) => e,
                None => unreachable!("robot kind {} was never registered", self.0),
            }
        }
    }

    /// The model of this kind.
    #[must_use]
    pub fn model(self) -> &'static RobotModel {
        &self.entry().model
    }

    /// The description of this kind, in SI units.
    #[must_use]
    pub fn description(self) -> &'static RobotDescription {
        &self.entry().description
    }

    /// The kind's name (its model's name, as on the wire).
    #[must_use]
    pub fn as_str(self) -> &'static str {
        &self.model().name
    }

    /// Every kind known to this process: the built-in ones, then the registered models.
    #[must_use]
    pub fn registered() -> Vec<RobotKind> {
        let n = COUNT.load(Ordering::Acquire);
        (0..n)
            .filter(|&i| i < BUILT_IN_COUNT || SLOTS[i].get().is_some())
            .filter_map(|i| u16::try_from(i).ok().map(RobotKind))
            .collect()
    }

    /// The kind of the model named `name`, if it is known.
    #[must_use]
    pub fn find(name: &str) -> Option<RobotKind> {
        Self::registered().into_iter().find(|k| k.as_str() == name)
    }

    /// Makes `model` a kind of this process. The same model again (same name and files) is
    /// the kind it already is.
    ///
    /// # Errors
    /// A model of that name with other files is known, or [`MAX_MODELS`] are.
    pub fn register(model: RobotModel) -> Result<RobotKind, RegisterError> {
        let _guard = REGISTER
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(k) = Self::find(&model.name) {
            let have = &k.model().hash;
            return if *have == model.hash {
                Ok(k)
            } else {
                Err(RegisterError::Conflict {
                    name: model.name,
                    have: have.clone(),
                    offered: model.hash,
                })
            };
        }
        let i = COUNT.load(Ordering::Acquire);
        let Some(slot) = SLOTS.get(i) else {
            return Err(RegisterError::Full);
        };
        let index = u16::try_from(i).map_err(|_| RegisterError::Full)?;
        let kind = RobotKind(index);
        let description = model.description(kind);
        let entry: &'static Entry = Box::leak(Box::new(Entry { model, description }));
        if slot.set(entry).is_err() {
            return Err(RegisterError::Full);
        }
        COUNT.store(i + 1, Ordering::Release);
        Ok(kind)
    }

    /// The known kinds' names, comma-separated (for error messages and help).
    #[must_use]
    pub fn names() -> String {
        Self::registered()
            .into_iter()
            .map(RobotKind::as_str)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl std::fmt::Debug for RobotKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "RobotKind({})", self.as_str())
    }
}

impl std::fmt::Display for RobotKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A robot kind name this process does not know.
#[derive(Debug, Clone, thiserror::Error)]
#[error("unknown robot kind `{0}`; known kinds: {known}", known = RobotKind::names())]
pub struct UnknownKind(pub String);

impl UnknownKind {
    /// The unknown name an error message of this type carries (a decoder's message embeds
    /// it): a node meeting a model it lacks learns its name from the failure, and fetches it.
    #[must_use]
    pub fn name_in(message: &str) -> Option<&str> {
        let rest = message.split_once("unknown robot kind `")?.1;
        let name = rest.split_once('`')?.0;
        crate::robot_model::is_model_name(name).then_some(name)
    }
}

impl std::str::FromStr for RobotKind {
    type Err = UnknownKind;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        RobotKind::find(s).ok_or_else(|| UnknownKind(s.to_owned()))
    }
}

impl Serialize for RobotKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for RobotKind {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = std::borrow::Cow::<'de, str>::deserialize(d)?;
        name.parse().map_err(serde::de::Error::custom)
    }
}

impl schemars::JsonSchema for RobotKind {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "RobotKind".into()
    }

    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "type": "string",
            "description": "A robot model's name: a built-in kind (wiring7, jackal, jetcobot, ur5) or the name of a model folder the node knows (1-64 of a-z, 0-9, - and _).",
            "pattern": "^[a-z0-9][a-z0-9_-]{0,63}$"
        })
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::robot_model::{load, ModelFiles};

    fn toy(name: &str, velocity: f64) -> RobotModel {
        let urdf = format!(
            r#"<robot name="t"><link name="a"/><link name="b"/>
            <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
            <limit lower="-1" upper="1" velocity="{velocity}" effort="1"/></joint></robot>"#
        );
        let mut f = ModelFiles::new();
        f.insert("t.urdf", urdf.into_bytes()).unwrap();
        load(name, f).unwrap()
    }

    #[test]
    fn the_built_in_kinds_keep_their_names_and_order() {
        let names: Vec<&str> = RobotKind::ALL.iter().map(|k| k.as_str()).collect();
        assert_eq!(names, ["wiring7", "jackal", "jetcobot", "ur5"]);
        assert!(RobotKind::ALL.iter().all(|k| k.is_built_in()));
        assert_eq!(
            serde_json::to_string(&RobotKind::Jetcobot).unwrap(),
            "\"jetcobot\""
        );
        let k: RobotKind = serde_json::from_str("\"ur5\"").unwrap();
        assert_eq!(k, RobotKind::Ur5);
    }

    #[test]
    fn a_registered_model_is_a_kind_like_the_built_in_ones() {
        let err = "reg-toy".parse::<RobotKind>().unwrap_err().to_string();
        assert!(
            err.starts_with("unknown robot kind `reg-toy`; known kinds: wiring7"),
            "{err}"
        );
        let k = RobotKind::register(toy("reg-toy", 2.0)).unwrap();
        assert!(!k.is_built_in());
        assert_eq!(k.as_str(), "reg-toy");
        assert_eq!(k.description().kind, k);
        assert!((k.description().joints[0].max_velocity - 2.0).abs() < 1e-12);
        assert_eq!("reg-toy".parse::<RobotKind>().unwrap(), k);
        let back: RobotKind = serde_json::from_str("\"reg-toy\"").unwrap();
        assert_eq!(back, k);
        assert!(RobotKind::registered().contains(&k));
        // The same files again are the same kind; other files under the name are refused.
        assert_eq!(RobotKind::register(toy("reg-toy", 2.0)).unwrap(), k);
        let e = RobotKind::register(toy("reg-toy", 3.0)).unwrap_err();
        assert!(matches!(e, RegisterError::Conflict { .. }), "{e}");
        assert!(RobotKind::names().contains("reg-toy"));
        let e = serde_json::from_str::<RobotKind>("\"not-yet\"").unwrap_err();
        assert_eq!(UnknownKind::name_in(&e.to_string()), Some("not-yet"));
        assert_eq!(UnknownKind::name_in("unknown robot kind `A B`"), None);
    }
}
