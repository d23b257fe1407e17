//! Collision worlds and motion planning for the Twinmesh arms and the jackal. **No network
//! I/O**: everything here is a function of robot descriptions, scene documents and joint
//! values; twin-core's services wrap it.
//!
//! * [`collision`]: a robot's links as parry shapes from its URDF collision geometry, posed by
//!   forward kinematics along the URDF tree, an allowed-collision matrix, scene objects, yes/no
//!   checks and distance queries.
//! * [`checker`]: what the planner asks of a collision model, answered by both worlds.
//! * [`scene`]: the scene document of a cell (boxes, cylinders, spheres, grids of pillars).
//! * [`jerk`]: jerk-limited time parameterisation (Ruckig's profiles) of planned paths.
//! * [`rrt`], [`post`], [`plan`]: `RRTConnect`, post-processing, the pipeline.
//! * [`rehearse`]: simulation mode, a trajectory stepped on the virtual robot.
//! * [`calibrate`]: rehearsed vs measured motion, and the servo model re-estimated from it.
//! * [`peers`]: a planning problem as the peer planners (OMPL, roboplan) read it.
//! * [`mobile`]: the jackal's floor planner and path tracker.
//! * [`spheres`]: each link as spheres, and the planner's fast collision check on them.

// Every public item is documented (the API reference is read by users of the crate).
#![warn(missing_docs)]

pub mod calibrate;
pub mod checker;
pub mod collision;
pub mod jerk;
pub mod mobile;
pub mod peers;
pub mod plan;
pub mod post;
pub mod rehearse;
pub mod rrt;
pub mod scene;
pub mod spheres;
pub mod wiring;
