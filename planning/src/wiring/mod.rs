//! The harness wiring task of seed 000: a blueprint ([`blueprint`]) becomes, per wire segment,
//! a routed cable path on the bench ([`route`]), the gripper's Cartesian path along it
//! ([`path`]) and joint paths by the hierarchical IK with the rail coordinated ([`ik`]).

pub mod blueprint;
pub mod ik;
pub mod path;
pub mod route;
