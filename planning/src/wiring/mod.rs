//! The harness wiring task of seed 000: a blueprint ([`blueprint`]) becomes, per wire segment,
//! a routed cable on the bench ([`route`]), the gripper's Cartesian path along it ([`path`]),
//! joint paths by the hierarchical IK with the rail coordinated ([`ik`], next to two naive rail
//! policies) and the controller's trajectories, one per phase ([`timing`]).

pub mod blueprint;
pub mod ik;
pub mod path;
pub mod route;
pub mod timing;
