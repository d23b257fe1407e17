//! The twin's OPC UA Robotics server (`twin-core --opcua`): every mirrored robot as an
//! OPC 40010-1 `MotionDeviceSystem`, built on the OPC Foundation's `NodeSet2` files
//! (`twin-core/opcua/nodesets/`, vendored from the npm package `node-opcua-nodesets` with
//! their licences) loaded by async-opcua's `NodeSet2` importer.
//!
//! * [`tree`]: one robot's instance tree and the values it takes from the mirror;
//! * [`OpcuaRobotics`]: the server (security, users, the task that updates the values).

mod server;
pub mod tree;
pub mod values;

pub use server::{OpcuaConfig, OpcuaFeed, OpcuaRobotics, APPLICATION_URI, TWINMESH_URI};

use opcua::nodes::{NodeSet2Import, NodeSetImport};
use opcua::server::address_space::AddressSpace;
use opcua::types::{NodeId, ObjectTypeId, QualifiedName};

/// `http://opcfoundation.org/UA/DI/` (OPC 10000-100, Devices).
pub const DI_URI: &str = "http://opcfoundation.org/UA/DI/";
/// `http://opcfoundation.org/UA/IA/` (OPC 10000-200, Industrial Automation).
pub const IA_URI: &str = "http://opcfoundation.org/UA/IA/";
/// `http://opcfoundation.org/UA/Robotics/` (OPC 40010-1).
pub const ROBOTICS_URI: &str = "http://opcfoundation.org/UA/Robotics/";

const DI: &str = include_str!("../../opcua/nodesets/Opc.Ua.Di.NodeSet2.xml");
const IA: &str = include_str!("../../opcua/nodesets/Opc.Ua.IA.NodeSet2.xml");
const ROBOTICS: &str = include_str!("../../opcua/nodesets/Opc.Ua.Robotics.NodeSet2.xml");

/// `xml` with the white space inside its `ByteString` values (`<ByteString>`,
/// `<uax:ByteString>`) removed: the vendored DI and IA files break their base64 type
/// dictionaries into lines, which async-opcua's loader does not decode (it warned once per
/// value, with every line of it, and loaded them empty).
#[must_use]
pub fn joined_byte_strings(xml: &str) -> std::borrow::Cow<'_, str> {
    if !xml.contains("ByteString") {
        return std::borrow::Cow::Borrowed(xml);
    }
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(at) = rest.find('<') {
        let tag = &rest[at + 1..];
        let name_len = tag
            .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
            .unwrap_or(tag.len());
        let name = &tag[..name_len];
        let local = name.rsplit(':').next().unwrap_or(name);
        let Some(start_end) = tag.find('>').map(|i| at + 1 + i + 1) else {
            break;
        };
        let close = format!("</{name}>");
        let value_end = (local == "ByteString" && !rest[at..start_end].ends_with("/>"))
            .then(|| rest[start_end..].find(&close).map(|i| start_end + i))
            .flatten();
        if let Some(end) = value_end {
            out.push_str(&rest[..start_end]);
            out.extend(rest[start_end..end].chars().filter(|c| !c.is_whitespace()));
            out.push_str(&close);
            rest = &rest[end + close.len()..];
        } else {
            out.push_str(&rest[..=at]);
            rest = &rest[at + 1..];
        }
    }
    out.push_str(rest);
    std::borrow::Cow::Owned(out)
}

/// The importers of DI, IA and Robotics, in dependency order.
///
/// # Errors
/// A `NodeSet2` file does not parse (the vendored files do).
pub fn imports() -> Result<Vec<Box<dyn NodeSetImport>>, String> {
    [("DI", DI), ("IA", IA), ("Robotics", ROBOTICS)]
        .into_iter()
        .map(|(name, xml)| {
            NodeSet2Import::new_str("en", &joined_byte_strings(xml), Vec::new())
                .map(|i| Box::new(i) as Box<dyn NodeSetImport>)
                .map_err(|e| format!("the {name} NodeSet2 file: {e}"))
        })
        .collect()
}

/// The object types with browse names `names` in namespace `ns` of `space` (the imported
/// companion specifications' address space), found among the descendants of
/// `BaseObjectType`.
#[must_use]
pub fn object_types(space: &AddressSpace, ns: u16, names: &[&str]) -> Vec<Option<NodeId>> {
    let mut tree = opcua::nodes::DefaultTypeTree::new();
    space.load_into_type_tree(&mut tree);
    let base: NodeId = ObjectTypeId::BaseObjectType.into();
    let all = tree.get_all_children(&base);
    names
        .iter()
        .map(|name| {
            let want = QualifiedName::new(ns, *name);
            all.iter()
                .find(|id| {
                    space
                        .find(**id)
                        .is_some_and(|n| n.as_node().browse_name() == &want)
                })
                .map(|id| (*id).clone())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use opcua::server::node_manager::memory::{simple_node_manager_imports, SimpleNodeManager};
    use opcua::server::ServerBuilder;

    /// The types a `MotionDeviceSystem` is made of, as OPC 40010-1 names them.
    const TYPES: [&str; 9] = [
        "MotionDeviceSystemType",
        "MotionDeviceType",
        "AxisType",
        "PowerTrainType",
        "MotorType",
        "ControllerType",
        "SafetyStateType",
        "EmergencyStopFunctionType",
        "ProtectiveStopFunctionType",
    ];

    #[test]
    fn the_type_dictionaries_base64_is_joined_and_decodes() {
        let mut values = 0;
        for (xml, open, close) in [
            (DI, "<ByteString", "</ByteString>"),
            (IA, "<uax:ByteString", "</uax:ByteString>"),
        ] {
            let joined = joined_byte_strings(xml);
            for part in joined.split(open).skip(1) {
                let value = part
                    .split_once('>')
                    .and_then(|(_, v)| v.split_once(close))
                    .map(|(v, _)| v)
                    .unwrap();
                assert!(!value.chars().any(char::is_whitespace));
                assert!(opcua::types::ByteString::from_base64(value).is_some());
                values += 1;
            }
        }
        assert_eq!(values, 4);
        // Elsewhere the text is unchanged.
        assert_eq!(joined_byte_strings("<a>b c</a>"), "<a>b c</a>");
        assert_eq!(
            joined_byte_strings(
                "<ByteString/><x> y</x><ua:ByteString a=\"1\">QU\n Jj</ua:ByteString> <y>"
            ),
            "<ByteString/><x> y</x><ua:ByteString a=\"1\">QUJj</ua:ByteString> <y>"
        );
    }

    #[tokio::test(flavor = "multi_thread")]
    async fn the_robotics_types_load_from_the_nodesets_and_are_found_by_name() {
        let pki = std::env::temp_dir().join("twinmesh-opcua-robotics-test-pki");
        let (_server, handle) = ServerBuilder::new_anonymous("twinmesh test")
            .create_sample_keypair(true)
            .pki_dir(&pki)
            .with_node_manager(simple_node_manager_imports(imports().unwrap(), "robotics"))
            .build()
            .unwrap();
        let ns = handle.get_namespace_index(ROBOTICS_URI).unwrap();
        for uri in [DI_URI, IA_URI] {
            assert!(handle.get_namespace_index(uri).is_some(), "{uri}");
        }
        let manager = handle
            .node_managers()
            .get_of_type::<SimpleNodeManager>()
            .unwrap();
        let space = manager.address_space().read();
        let found = object_types(&space, ns, &TYPES);
        for (t, id) in TYPES.iter().zip(&found) {
            assert!(id.is_some(), "{t} not found");
        }
        // The one the specification numbers 1002.
        assert_eq!(found[0], Some(NodeId::new(ns, 1002u32)));
    }
}
