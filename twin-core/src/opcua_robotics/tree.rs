//! One mirrored robot as an OPC 40010-1 `MotionDeviceSystem`: its instance tree (objects typed
//! by the loaded companion specifications, browse names in their namespaces) and the variables
//! that show its mirrored state (their values: [`super::values`]).
//!
//! ```text
//! DeviceSet (DI)
//! └─ <robot>                  MotionDeviceSystemType
//!    ├─ MotionDevices
//!    │  └─ <kind>             MotionDeviceType: Manufacturer, Model, ProductCode, SerialNumber,
//!    │     │                  MotionDeviceCategory, ParameterSet {SpeedOverride, InControl}
//!    │     ├─ Axes/<joint>    AxisType: MotionProfile, ParameterSet {ActualPosition, ActualSpeed}
//!    │     ├─ PowerTrains/<joint>  PowerTrainType ─ Motor (MotorType: ParameterSet
//!    │     │                  {MotorTemperature, tw:Effort, tw:MotorCurrent})
//!    │     └─ AdditionalComponents/Gripper  AuxiliaryComponentType: ParameterSet
//!    │                        {tw:Opening, tw:CommandedOpening, tw:Gripping, tw:MotorCurrent}
//!    ├─ Controllers/Controller  ControllerType: CurrentUser, Software/twin-core,
//!    │                        TaskControls/Trajectory, ParameterSet {tw:Mode, tw:Online, ...}
//!    └─ SafetyStates/SafetyState  SafetyStateType: ParameterSet {EmergencyStop,
//!                             ProtectiveStop, OperationalMode}, EmergencyStopFunctions/EStop,
//!                             ProtectiveStopFunctions/TwinInterlocks
//! ```
//!
//! Units are the specification's: axis positions in degrees or millimetres, speeds in degrees
//! or millimetres per second (UNECE codes in each `EngineeringUnits`).

use opcua::nodes::{ObjectBuilder, VariableBuilder};
use opcua::server::address_space::AddressSpace;
use opcua::types::{
    DataTypeId, EUInformation, ExtensionObject, LocalizedText, NodeId, ObjectTypeId, QualifiedName,
    UAString, VariableTypeId, Variant,
};
use protocol::robots::{JointType, RobotKind};

use super::values::Source;

/// The namespaces and types the tree is made of (indices of the running server).
#[derive(Debug, Clone)]
pub struct Spec {
    /// DI's namespace index.
    pub di: u16,
    /// Robotics' namespace index.
    pub robotics: u16,
    /// Twinmesh's own namespace index (instances and vendor parameters).
    pub twinmesh: u16,
    /// The object types, by [`TYPES`] order.
    pub types: Vec<NodeId>,
    /// The twin's safety interlocks are on (`ProtectiveStopFunction.Enabled`).
    pub interlocks: bool,
}

/// The object types the tree uses, `(is DI, browse name)`, in [`Spec::types`] order.
pub const TYPES: [(bool, &str); 12] = [
    (false, "MotionDeviceSystemType"),
    (false, "MotionDeviceType"),
    (false, "AxisType"),
    (false, "PowerTrainType"),
    (false, "MotorType"),
    (false, "ControllerType"),
    (false, "SafetyStateType"),
    (false, "EmergencyStopFunctionType"),
    (false, "ProtectiveStopFunctionType"),
    (false, "AuxiliaryComponentType"),
    (false, "TaskControlType"),
    (true, "SoftwareType"),
];

#[derive(Clone, Copy)]
enum T {
    System,
    Device,
    Axis,
    PowerTrain,
    Motor,
    Controller,
    Safety,
    EStopFunction,
    PStopFunction,
    Auxiliary,
    TaskControl,
    Software,
}

/// Robotics' reference types, by their numbers in the specification's `NodeSet2` file.
const MOVES: u32 = 18178;
const IS_DRIVEN_BY: u32 = 18180;
const HAS_SAFETY_STATES: u32 = 18182;
/// Robotics' `UserType` and its enumerations.
const USER_TYPE: u32 = 18175;
const OPERATIONAL_MODE_ENUM: u32 = 3006;
const AXIS_MOTION_PROFILE_ENUM: u32 = 3008;
const MOTION_DEVICE_CATEGORY_ENUM: u32 = 18193;

/// A unit of measure, UNECE Recommendation 20 (the OPC UA `EUInformation` encoding).
#[derive(Debug, Clone, Copy)]
struct Unit {
    code: &'static str,
    name: &'static str,
}

const DEGREE: Unit = Unit::new("DD", "°");
const MILLIMETRE: Unit = Unit::new("MMT", "mm");
const DEGREE_PER_SECOND: Unit = Unit::new("E96", "°/s");
const MILLIMETRE_PER_SECOND: Unit = Unit::new("C16", "mm/s");
const AMPERE: Unit = Unit::new("AMP", "A");
const NEWTON_METRE: Unit = Unit::new("NU", "N·m");
const NEWTON: Unit = Unit::new("NEW", "N");
const PERCENT: Unit = Unit::new("P1", "%");
const DEGREE_CELSIUS: Unit = Unit::new("CEL", "°C");
const HERTZ: Unit = Unit::new("HTZ", "Hz");

impl Unit {
    const fn new(code: &'static str, name: &'static str) -> Self {
        Self { code, name }
    }

    /// The `EUInformation`: the unit id is the common code's ASCII bytes, big-endian.
    fn information(self) -> EUInformation {
        let unit_id = self
            .code
            .bytes()
            .fold(0i32, |id, b| (id << 8) | i32::from(b));
        EUInformation {
            namespace_uri: "http://www.opcfoundation.org/UA/units/un/cefact".into(),
            unit_id,
            display_name: LocalizedText::new("", self.name),
            description: LocalizedText::null(),
        }
    }
}

/// The nodes of one robot.
#[derive(Debug, Default)]
pub struct RobotNodes {
    /// Every node made for the robot (removed with it).
    pub all: Vec<NodeId>,
    pub(super) variables: Vec<(NodeId, Source)>,
}

/// The companion specifications' manufacturer of a kind (the description's model).
fn manufacturer(kind: RobotKind) -> &'static str {
    match kind {
        RobotKind::Ur5 => "Universal Robots",
        RobotKind::Jackal => "Clearpath Robotics",
        RobotKind::Jetcobot => "Yahboom",
        RobotKind::Wiring7 => "unknown (seed 000's robotic wiring platform)",
        _ => kind
            .model()
            .manifest
            .manufacturer
            .as_deref()
            .unwrap_or("unknown"),
    }
}

struct Build<'a> {
    space: &'a mut AddressSpace,
    spec: &'a Spec,
    robot: &'a str,
    nodes: RobotNodes,
}

impl Build<'_> {
    fn id(&self, path: &str) -> NodeId {
        NodeId::new(self.spec.twinmesh, format!("{}{path}", self.robot))
    }

    /// An object at `path` (its parent's path plus `/name`), a component of `parent`.
    fn object(&mut self, parent: &str, ns: u16, name: &str, type_def: NodeId) -> String {
        let path = format!("{parent}/{name}");
        let id = self.id(&path);
        let browse = QualifiedName::new(ns, name);
        ObjectBuilder::new(&id, browse, name)
            .component_of(self.id(parent))
            .has_type_definition(type_def)
            .insert(self.space);
        self.nodes.all.push(id);
        path
    }

    fn typed(&mut self, parent: &str, ns: u16, name: &str, t: T) -> String {
        let type_def = self.spec.types[t as usize].clone();
        self.object(parent, ns, name, type_def)
    }

    fn folder(&mut self, parent: &str, name: &str) -> String {
        self.object(
            parent,
            self.spec.robotics,
            name,
            ObjectTypeId::FolderType.into(),
        )
    }

    fn parameter_set(&mut self, parent: &str) -> String {
        self.object(
            parent,
            self.spec.di,
            "ParameterSet",
            ObjectTypeId::BaseObjectType.into(),
        )
    }

    fn property(&mut self, parent: &str, ns: u16, name: &str, value: Variant, data_type: NodeId) {
        let path = format!("{parent}/{name}");
        let id = self.id(&path);
        VariableBuilder::new(&id, QualifiedName::new(ns, name), name)
            .property_of(self.id(parent))
            .has_type_definition(VariableTypeId::PropertyType)
            .data_type(data_type)
            .value(value)
            .insert(self.space);
        self.nodes.all.push(id);
    }

    fn text(&mut self, parent: &str, name: &str, text: &str) {
        let di = self.spec.di;
        self.property(
            parent,
            di,
            name,
            LocalizedText::new("", text).into(),
            DataTypeId::LocalizedText.into(),
        );
    }

    fn string(&mut self, parent: &str, ns: u16, name: &str, text: &str) {
        self.property(
            parent,
            ns,
            name,
            UAString::from(text).into(),
            DataTypeId::String.into(),
        );
    }

    /// A data variable fed from `source` (an analog one, with its `EngineeringUnits`, when
    /// given a unit).
    #[allow(clippy::too_many_arguments)]
    fn variable(
        &mut self,
        parent: &str,
        ns: u16,
        name: &str,
        data_type: NodeId,
        unit: Option<Unit>,
        source: Source,
        description: Option<&str>,
    ) -> NodeId {
        let path = format!("{parent}/{name}");
        let id = self.id(&path);
        let type_def = if unit.is_some() {
            VariableTypeId::AnalogUnitType
        } else {
            VariableTypeId::BaseDataVariableType
        };
        let mut b = VariableBuilder::new(&id, QualifiedName::new(ns, name), name)
            .component_of(self.id(parent))
            .has_type_definition(type_def)
            .data_type(data_type);
        if source == Source::Faults {
            b = b.value_rank(1).array_dimensions(&[0]);
        }
        if let Some(d) = description {
            b = b.description(d);
        }
        b.insert(self.space);
        self.nodes.all.push(id.clone());
        self.nodes.variables.push((id.clone(), source));
        if let Some(u) = unit {
            self.property(
                &path,
                0,
                "EngineeringUnits",
                ExtensionObject::new(u.information()).into(),
                DataTypeId::EUInformation.into(),
            );
        }
        id
    }

    fn reference(&mut self, from: &NodeId, to: &NodeId, reference_type: u32) {
        self.space
            .insert_reference(from, to, NodeId::new(self.spec.robotics, reference_type));
    }
}

/// Builds the `MotionDeviceSystem` of `robot` (a `kind`) under DI's `DeviceSet`.
pub fn build(space: &mut AddressSpace, spec: &Spec, robot: &str, kind: RobotKind) -> RobotNodes {
    let mut b = Build {
        space,
        spec,
        robot,
        nodes: RobotNodes::default(),
    };
    let (di, tw) = (spec.di, spec.twinmesh);
    let description = kind.description();
    // The system, a component of DeviceSet (ns=DI;i=5001).
    let root = String::new();
    let id = b.id(&root);
    ObjectBuilder::new(&id, QualifiedName::new(tw, robot), robot)
        .component_of(NodeId::new(di, 5001u32))
        .has_type_definition(spec.types[T::System as usize].clone())
        .description(format!("{}, mirrored by Twinmesh", description.title))
        .insert(b.space);
    b.nodes.all.push(id);

    device(&mut b, kind);
    let controller = controller(&mut b, kind);
    let safety = safety(&mut b);
    let (controller_id, safety_id) = (b.id(&controller), b.id(&safety));
    b.reference(&controller_id, &safety_id, HAS_SAFETY_STATES);
    b.nodes
}

/// The motion device: its axes, power trains and gripper.
fn device(b: &mut Build<'_>, kind: RobotKind) {
    let (rob, di, tw) = (b.spec.robotics, b.spec.di, b.spec.twinmesh);
    let root = String::new();
    let robot = b.robot;
    let description = kind.description();
    // The motion device.
    let devices = b.folder(&root, "MotionDevices");
    let device = b.typed(&devices, tw, kind.as_str(), T::Device);
    b.text(&device, "Manufacturer", manufacturer(kind));
    b.text(&device, "Model", &description.title);
    b.string(&device, di, "ProductCode", kind.as_str());
    b.string(&device, di, "SerialNumber", robot);
    let category = i32::from(!description.is_mobile());
    b.property(
        &device,
        rob,
        "MotionDeviceCategory",
        Variant::Int32(category),
        NodeId::new(rob, MOTION_DEVICE_CATEGORY_ENUM),
    );
    let params = b.parameter_set(&device);
    b.variable(
        &params,
        rob,
        "SpeedOverride",
        DataTypeId::Double.into(),
        None,
        Source::SpeedOverride,
        Some("Twinmesh's controllers have no speed override: always 1 (100 %)"),
    );
    b.variable(
        &params,
        rob,
        "InControl",
        DataTypeId::Boolean.into(),
        None,
        Source::InControl,
        Some("The robot is online and its e-stop is released"),
    );

    let axes = b.folder(&device, "Axes");
    let trains = b.folder(&device, "PowerTrains");
    for (j, joint) in description.joints.iter().enumerate() {
        axis(b, kind, (&axes, &trains), j, joint);
    }
    if description.gripper.is_some() {
        gripper(b, kind, &device);
    }
}

/// One joint's axis and power train (its motor), referring to each other.
fn axis(
    b: &mut Build<'_>,
    kind: RobotKind,
    (axes, trains): (&str, &str),
    j: usize,
    joint: &protocol::robots::JointSpec,
) {
    let (rob, di, tw) = (b.spec.robotics, b.spec.di, b.spec.twinmesh);
    let robot = b.robot;
    let description = kind.description();
    let linear = joint.joint_type == JointType::Prismatic;
    let axis = b.typed(axes, tw, &joint.name, T::Axis);
    let profile = match joint.joint_type {
        JointType::Revolute => 1,
        JointType::Continuous => 2,
        JointType::Prismatic => 3,
    };
    b.property(
        &axis,
        rob,
        "MotionProfile",
        Variant::Int32(profile),
        NodeId::new(rob, AXIS_MOTION_PROFILE_ENUM),
    );
    let p = b.parameter_set(&axis);
    let (position_unit, speed_unit) = if linear {
        (MILLIMETRE, MILLIMETRE_PER_SECOND)
    } else {
        (DEGREE, DEGREE_PER_SECOND)
    };
    let double: NodeId = DataTypeId::Double.into();
    b.variable(
        &p,
        rob,
        "ActualPosition",
        double.clone(),
        Some(position_unit),
        Source::Position { joint: j, linear },
        None,
    );
    b.variable(
        &p,
        rob,
        "ActualSpeed",
        double.clone(),
        Some(speed_unit),
        Source::Speed { joint: j, linear },
        None,
    );

    let train = b.typed(trains, tw, &joint.name, T::PowerTrain);
    let motor = b.typed(&train, tw, "Motor", T::Motor);
    b.text(&motor, "Manufacturer", manufacturer(kind));
    b.text(
        &motor,
        "Model",
        &format!("{} {} motor", kind.as_str(), joint.name),
    );
    b.string(&motor, di, "ProductCode", kind.as_str());
    b.string(
        &motor,
        di,
        "SerialNumber",
        &format!("{robot}/{}", joint.name),
    );
    let mp = b.parameter_set(&motor);
    b.variable(
        &mp,
        rob,
        "MotorTemperature",
        double.clone(),
        Some(DEGREE_CELSIUS),
        Source::Unmeasured,
        Some("Not measured: the robot's telemetry has no motor temperature"),
    );
    b.variable(
        &mp,
        tw,
        "Effort",
        double.clone(),
        Some(if linear { NEWTON } else { NEWTON_METRE }),
        Source::Effort { joint: j },
        Some("The joint's measured effort (torque, or force for a linear axis)"),
    );
    let motor_index = description.mobile_base.as_ref().and_then(|base| {
        base.motors
            .iter()
            .position(|m| joint.name.starts_with(m.as_str()))
    });
    if let Some(motor) = motor_index {
        b.variable(
            &mp,
            tw,
            "MotorCurrent",
            double.clone(),
            Some(AMPERE),
            Source::MotorCurrent { motor },
            Some("The drive motor's measured current"),
        );
    }
    let (axis_id, train_id) = (b.id(&axis), b.id(&train));
    b.reference(&axis_id, &train_id, IS_DRIVEN_BY);
    b.reference(&train_id, &axis_id, MOVES);
}

/// The gripper, an auxiliary component of the motion device.
fn gripper(b: &mut Build<'_>, kind: RobotKind, device: &str) {
    let (di, tw) = (b.spec.di, b.spec.twinmesh);
    let extra = b.folder(device, "AdditionalComponents");
    let gripper = b.typed(&extra, tw, "Gripper", T::Auxiliary);
    b.string(
        &gripper,
        di,
        "ProductCode",
        &format!("{} gripper", kind.as_str()),
    );
    let gp = b.parameter_set(&gripper);
    let double: NodeId = DataTypeId::Double.into();
    b.variable(
        &gp,
        tw,
        "Opening",
        double.clone(),
        Some(PERCENT),
        Source::GripperOpening,
        Some("Jaw opening"),
    );
    b.variable(
        &gp,
        tw,
        "CommandedOpening",
        double.clone(),
        Some(PERCENT),
        Source::GripperCommanded,
        Some("The opening last commanded, when the controller reports it"),
    );
    b.variable(
        &gp,
        tw,
        "Gripping",
        DataTypeId::Boolean.into(),
        None,
        Source::Gripping,
        Some("The jaws hold an object"),
    );
    b.variable(
        &gp,
        tw,
        "MotorCurrent",
        double,
        Some(AMPERE),
        Source::GripperCurrent,
        Some("The gripper motor's measured current"),
    );
}

/// The controller: its user, software, task control and status.
fn controller(b: &mut Build<'_>, kind: RobotKind) -> String {
    let (rob, di, tw) = (b.spec.robotics, b.spec.di, b.spec.twinmesh);
    let root = String::new();
    let robot = b.robot;
    // The controller.
    let controllers = b.folder(&root, "Controllers");
    let controller = b.typed(&controllers, tw, "Controller", T::Controller);
    b.text(&controller, "Manufacturer", "Twinmesh");
    b.text(
        &controller,
        "Model",
        &format!("{} controller (edge agent)", kind.as_str()),
    );
    b.string(&controller, di, "ProductCode", kind.as_str());
    b.string(&controller, di, "SerialNumber", robot);
    let user = b.object(&controller, rob, "CurrentUser", NodeId::new(rob, USER_TYPE));
    b.string(&user, rob, "Level", "");
    let software = b.folder(&controller, "Software");
    let twin = b.typed(&software, tw, "twin-core", T::Software);
    b.text(&twin, "Manufacturer", "Twinmesh");
    b.text(
        &twin,
        "Model",
        "twin-core (the twin that mirrors this controller)",
    );
    b.string(&twin, di, "SoftwareRevision", env!("CARGO_PKG_VERSION"));
    let tasks = b.folder(&controller, "TaskControls");
    let task = b.typed(&tasks, tw, "Trajectory", T::TaskControl);
    b.text(&task, "ComponentName", "The controller's trajectory");
    let tp = b.parameter_set(&task);
    b.variable(
        &tp,
        rob,
        "TaskProgramName",
        DataTypeId::String.into(),
        None,
        Source::TaskName,
        Some("The id of the current or last trajectory"),
    );
    b.variable(
        &tp,
        rob,
        "TaskProgramLoaded",
        DataTypeId::Boolean.into(),
        None,
        Source::TaskLoaded,
        Some("A trajectory is being executed"),
    );
    let cp = b.parameter_set(&controller);
    b.variable(
        &cp,
        tw,
        "Mode",
        DataTypeId::String.into(),
        None,
        Source::Mode,
        Some("The controller's mode: auto (executes the twin's trajectories) or manual"),
    );
    b.variable(
        &cp,
        tw,
        "Online",
        DataTypeId::Boolean.into(),
        None,
        Source::Online,
        Some("The robot's liveliness token is present"),
    );
    b.variable(
        &cp,
        tw,
        "ControlRate",
        DataTypeId::Double.into(),
        Some(HERTZ),
        Source::ControlRate,
        None,
    );
    b.variable(
        &cp,
        tw,
        "Faults",
        DataTypeId::String.into(),
        None,
        Source::Faults,
        Some("The controller's active faults"),
    );
    b.variable(
        &cp,
        tw,
        "EStopReason",
        DataTypeId::String.into(),
        None,
        Source::EStopReason,
        Some("Why the e-stop is engaged (empty when released)"),
    );
    controller
}

/// The safety state and its stop functions.
fn safety(b: &mut Build<'_>) -> String {
    let (rob, tw) = (b.spec.robotics, b.spec.twinmesh);
    let root = String::new();
    // The safety state.
    let states = b.folder(&root, "SafetyStates");
    let safety = b.typed(&states, tw, "SafetyState", T::Safety);
    let sp = b.parameter_set(&safety);
    b.variable(
        &sp,
        rob,
        "EmergencyStop",
        DataTypeId::Boolean.into(),
        None,
        Source::EmergencyStop,
        Some("The controller's e-stop is engaged (by an operator or a command)"),
    );
    b.variable(
        &sp,
        rob,
        "ProtectiveStop",
        DataTypeId::Boolean.into(),
        None,
        Source::ProtectiveStop,
        Some("The twin's safety interlocks (gripper over-current, proximity) stopped the robot"),
    );
    b.variable(
        &sp,
        rob,
        "OperationalMode",
        NodeId::new(rob, OPERATIONAL_MODE_ENUM),
        None,
        Source::OperationalMode,
        Some("auto: AUTOMATIC_EXTERNAL (the twin commands), manual: MANUAL_REDUCED_SPEED"),
    );
    let estops = b.folder(&safety, "EmergencyStopFunctions");
    let estop = b.typed(&estops, tw, "EStop", T::EStopFunction);
    b.string(&estop, rob, "Name", "controller e-stop");
    b.variable(
        &estop,
        rob,
        "Active",
        DataTypeId::Boolean.into(),
        None,
        Source::EmergencyStop,
        None,
    );
    let pstops = b.folder(&safety, "ProtectiveStopFunctions");
    let pstop = b.typed(&pstops, tw, "TwinInterlocks", T::PStopFunction);
    b.string(&pstop, rob, "Name", "twin safety interlocks");
    let enabled = b.id(&format!("{pstop}/Enabled"));
    VariableBuilder::new(&enabled, QualifiedName::new(rob, "Enabled"), "Enabled")
        .component_of(b.id(&pstop))
        .has_type_definition(VariableTypeId::BaseDataVariableType)
        .data_type(DataTypeId::Boolean)
        .value(b.spec.interlocks)
        .insert(b.space);
    b.nodes.all.push(enabled);
    b.variable(
        &pstop,
        rob,
        "Active",
        DataTypeId::Boolean.into(),
        None,
        Source::ProtectiveStop,
        None,
    );
    safety
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_are_encoded_as_unece_common_codes() {
        // OPC 10000-8: the unit id is the common code's characters, one byte each.
        assert_eq!(DEGREE.information().unit_id, 17476);
        assert_eq!(MILLIMETRE.information().unit_id, 5_066_068);
        assert_eq!(DEGREE_PER_SECOND.information().unit_id, 4_536_630);
        assert_eq!(AMPERE.information().unit_id, 4_279_632);
        assert_eq!(NEWTON_METRE.information().unit_id, 20053);
    }
}
