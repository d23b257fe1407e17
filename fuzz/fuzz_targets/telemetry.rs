//! What twin-core decodes from the edge: every telemetry stream, through the catalogue.
#![no_main]
use protocol::messages::telemetry::Stream;
use protocol::Telemetry;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    for stream in Stream::ALL {
        // Never a panic; a document that decodes re-encodes to bytes that decode to the same
        // document on the same stream.
        if let Ok(doc) = Telemetry::decode(stream, data) {
            assert_eq!(doc.stream(), stream);
            let bytes = doc.encode().expect("a decoded document encodes");
            let again = Telemetry::decode(stream, &bytes).expect("an encoded document decodes");
            assert_eq!(doc, again);
        }
    }
});
