// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/fuzz_decode.rs.
//! cargo-fuzz target: decode arbitrary bytes; when decoding succeeds, encode
//! must succeed, decode back to the same document, and the canonical JSON
//! must parse back to the same bytes, and the validator must take it.  Lenient
//! decoding must not panic either.
//! Streaming decode must give the same OB3D-JSON text, or the same first error,
//! and the zero-copy view the same first error, or every value decode read.
#![no_main]

use libfuzzer_sys::fuzz_target;

/// The stream's OB3D-JSON text, or its first error; with a tiny window,
/// nearly every record meets the window's end.
fn streamed(data: &[u8], window: usize) -> Result<String, ob3d::Error> {
    let mut json = ob3d::JsonAssembler::new();
    let mut text = String::new();
    for item in ob3d::Stream::with_window(std::io::Cursor::new(data), window)? {
        json.item(&mut text, &item?);
    }
    json.finish(&mut text);
    Ok(text)
}

fuzz_target!(|data: &[u8]| {
    let whole = ob3d::decode(data, ob3d::Options::default());
    let expected = whole.as_ref().map(ob3d::to_json).map_err(Clone::clone);
    assert_eq!(streamed(data, 16), expected);
    assert_eq!(streamed(data, 1 << 18), expected);
    match (ob3d::view(data), &whole) {
        (Ok(v), Ok(doc)) => assert_eq!(v.digest(), ob3d::digest_of(doc)),
        (Err(e), Err(first)) => assert_eq!(&e, first),
        (v, d) => panic!("view and decode disagree: {:?} / {:?}", v.err(), d.as_ref().err()),
    }
    if let Ok(doc) = whole {
        let bytes = ob3d::encode(&doc).expect("a decoded document encodes");
        let again = ob3d::decode(&bytes, ob3d::Options::default()).expect("its encoding decodes");
        assert_eq!(doc, again);
        let parsed = ob3d::from_json(ob3d::to_json(&doc).as_bytes()).expect("its JSON parses");
        assert_eq!(ob3d::encode(&parsed).expect("and encodes"), bytes);
        for finding in ob3d::validate(&doc) {
            assert!(!finding.to_string().contains('\n'), "a finding is one line");
        }
    }
    if let Ok(doc) = ob3d::decode(data, ob3d::Options { lenient: true }) {
        let _ = ob3d::encode(&doc);
    }
});
