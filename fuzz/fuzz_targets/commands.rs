//! What an edge agent (emulated or bridged) decodes from the mesh: every command kind, through
//! the catalogue.
#![no_main]
use protocol::messages::command::CommandKind;
use protocol::Command;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    for kind in CommandKind::ALL {
        if let Ok(doc) = Command::decode(kind, data) {
            assert_eq!(doc.kind(), kind);
            let bytes = doc.encode().expect("a decoded command encodes");
            let again = Command::decode(kind, &bytes).expect("an encoded command decodes");
            assert_eq!(doc, again);
        }
    }
});
