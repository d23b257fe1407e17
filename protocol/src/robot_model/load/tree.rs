//! The URDF as a tree: each link's parent joint, the root, the chains between links and the
//! default flange; every broken tree refused by name.

use std::collections::{BTreeSet, HashMap};

use super::Errors;
use crate::robot_model::{ModelError, ModelProblem};

/// The URDF as a tree: each link's parent joint, the root.
pub(super) struct Tree<'a> {
    pub(super) robot: &'a urdf_rs::Robot,
    pub(super) parent: HashMap<&'a str, &'a urdf_rs::Joint>,
    pub(super) root: &'a str,
}

pub(super) fn is_moving(j: &urdf_rs::Joint) -> bool {
    matches!(
        j.joint_type,
        urdf_rs::JointType::Revolute
            | urdf_rs::JointType::Continuous
            | urdf_rs::JointType::Prismatic
    )
}

pub(super) fn joint_type_name(t: &urdf_rs::JointType) -> &'static str {
    match t {
        urdf_rs::JointType::Revolute => "revolute",
        urdf_rs::JointType::Continuous => "continuous",
        urdf_rs::JointType::Prismatic => "prismatic",
        urdf_rs::JointType::Fixed => "fixed",
        urdf_rs::JointType::Floating => "floating",
        urdf_rs::JointType::Planar => "planar",
        urdf_rs::JointType::Spherical => "spherical",
    }
}

impl<'a> Tree<'a> {
    #[allow(clippy::too_many_lines)] // one check per kind of broken tree
    pub(super) fn new(
        e: &Errors<'_>,
        file: &str,
        robot: &'a urdf_rs::Robot,
    ) -> Result<Self, ModelError> {
        let mut links = BTreeSet::new();
        for l in &robot.links {
            if !links.insert(l.name.as_str()) {
                return Err(e.at(
                    file,
                    format!("link `{}`", l.name),
                    "name",
                    ModelProblem::Duplicate(l.name.clone()),
                ));
            }
        }
        let mut names = BTreeSet::new();
        let mut parent: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
        for j in &robot.joints {
            let element = format!("joint `{}`", j.name);
            if !names.insert(j.name.as_str()) {
                return Err(e.at(
                    file,
                    element,
                    "name",
                    ModelProblem::Duplicate(j.name.clone()),
                ));
            }
            for (field, link) in [("parent", &j.parent.link), ("child", &j.child.link)] {
                if !links.contains(link.as_str()) {
                    return Err(e.at(
                        file,
                        element,
                        field,
                        ModelProblem::UnknownLink(link.clone()),
                    ));
                }
            }
            if matches!(
                j.joint_type,
                urdf_rs::JointType::Floating
                    | urdf_rs::JointType::Planar
                    | urdf_rs::JointType::Spherical
            ) {
                return Err(e.at(
                    file,
                    element,
                    "type",
                    ModelProblem::UnsupportedJoint(joint_type_name(&j.joint_type).into()),
                ));
            }
            if let Some(other) = parent.insert(j.child.link.as_str(), j) {
                return Err(e.at(
                    file,
                    element,
                    "child",
                    ModelProblem::Loop(format!(
                        "link `{}` is the child of `{}` and of `{}`",
                        j.child.link, other.name, j.name
                    )),
                ));
            }
        }
        let roots: Vec<&str> = links
            .iter()
            .copied()
            .filter(|l| !parent.contains_key(l))
            .collect();
        let root = match roots.as_slice() {
            [one] => *one,
            [] => {
                return Err(e.at(
                    file,
                    "(robot)",
                    "(joints)",
                    ModelProblem::Loop("every link has a parent joint".into()),
                ))
            }
            several => {
                return Err(e.at(
                    file,
                    "(robot)",
                    "(joints)",
                    ModelProblem::NotATree(several.iter().map(|s| (*s).to_owned()).collect()),
                ))
            }
        };
        // A cycle not reaching the root: a link whose ancestors never end.
        for l in &links {
            let mut link = *l;
            let mut steps = 0;
            while let Some(j) = parent.get(link) {
                link = j.parent.link.as_str();
                steps += 1;
                if steps > robot.joints.len() {
                    return Err(e.at(
                        file,
                        format!("link `{l}`"),
                        "(ancestors)",
                        ModelProblem::Loop(format!("link `{l}` is its own ancestor")),
                    ));
                }
            }
        }
        Ok(Self {
            robot,
            parent,
            root,
        })
    }

    pub(super) fn has_link(&self, name: &str) -> bool {
        self.robot.links.iter().any(|l| l.name == name)
    }

    /// The joints from `base` down to `tip`, base first; `None` when `tip` is not below `base`.
    pub(super) fn path(&self, base: &str, tip: &str) -> Option<Vec<&'a urdf_rs::Joint>> {
        let mut out = Vec::new();
        let mut link = tip;
        while link != base {
            let j = self.parent.get(link)?;
            out.push(*j);
            link = j.parent.link.as_str();
        }
        out.reverse();
        Some(out)
    }

    /// The default flange: the child of the last moving joint of the longest chain of moving
    /// non-mimic joints from `base`, fingers (trailing prismatic joints after revolute ones)
    /// left out, then on through single fixed children.
    pub(super) fn default_flange(&self, base: &str) -> Option<&'a str> {
        let mut best: Option<(usize, &str)> = None;
        for j in &self.robot.joints {
            if !is_moving(j) || j.mimic.is_some() {
                continue;
            }
            let Some(path) = self.path(base, &j.child.link) else {
                continue;
            };
            let mut moving: Vec<&urdf_rs::Joint> = path
                .into_iter()
                .filter(|j| is_moving(j) && j.mimic.is_none())
                .collect();
            let has_revolute = moving
                .iter()
                .any(|j| j.joint_type != urdf_rs::JointType::Prismatic);
            while has_revolute
                && moving
                    .last()
                    .is_some_and(|j| j.joint_type == urdf_rs::JointType::Prismatic)
            {
                moving.pop();
            }
            let Some(last) = moving.last() else { continue };
            if best.is_none_or(|(n, _)| moving.len() > n) {
                best = Some((moving.len(), last.child.link.as_str()));
            }
        }
        // On through fixed joints while the link has exactly one child and it is fixed (a
        // vendor's `flange` or `link8` after the last joint), stopping where the tree branches.
        best.map(|(_, mut link)| loop {
            let children: Vec<&urdf_rs::Joint> = self
                .robot
                .joints
                .iter()
                .filter(|j| j.parent.link == link)
                .collect();
            match children.as_slice() {
                [one] if one.joint_type == urdf_rs::JointType::Fixed => {
                    link = one.child.link.as_str();
                }
                _ => break link,
            }
        })
    }

    /// True when `link` is `top` or below it through fixed joints only.
    pub(super) fn fixed_below(&self, top: &str, link: &str) -> bool {
        self.path(top, link)
            .is_some_and(|p| p.iter().all(|j| j.joint_type == urdf_rs::JointType::Fixed))
    }
}
