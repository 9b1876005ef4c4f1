// Generated from schema/ob3d.yaml, schema version 1.31, by ob3d generate v0.1.0; do not edit.
// Copied from generator/ob3dgen/runtime/rust/fuzz_decode.rs.
//! cargo-fuzz target: decode arbitrary bytes; when decoding succeeds, encode
//! must succeed, decode back to the same document, and the canonical JSON
//! must parse back to the same bytes.  Lenient decoding must not panic either.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(doc) = ob3d::decode(data, ob3d::Options::default()) {
        let bytes = ob3d::encode(&doc).expect("a decoded document encodes");
        let again = ob3d::decode(&bytes, ob3d::Options::default()).expect("its encoding decodes");
        assert_eq!(doc, again);
        let parsed = ob3d::from_json(ob3d::to_json(&doc).as_bytes()).expect("its JSON parses");
        assert_eq!(ob3d::encode(&parsed).expect("and encodes"), bytes);
    }
    if let Ok(doc) = ob3d::decode(data, ob3d::Options { lenient: true }) {
        let _ = ob3d::encode(&doc);
    }
});
