/// Decodes `data` as `T`: never a panic; a document that decodes re-encodes to bytes that
/// decode to the same document.
pub fn round_trip<T>(data: &[u8])
where
    T: protocol::Document + PartialEq + std::fmt::Debug,
{
    if let Ok(doc) = protocol::decode::<T>(data) {
        let bytes = protocol::encode(&doc).expect("a decoded document encodes");
        let again = protocol::decode::<T>(&bytes).expect("an encoded document decodes");
        assert_eq!(doc, again);
    }
}
