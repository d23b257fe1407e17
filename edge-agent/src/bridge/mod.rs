//! Bridges to real devices (`edge-agent --source modbus|opcua`, issue 10, in progress): the
//! mapping file that says where each telemetry field and command lives on the device.

pub mod mapping;
pub mod modbus;
pub mod opcua;
pub mod opcua_server;
pub mod plc;
pub mod run;
pub mod sample;
pub mod values;
