//! Tests of the Rust codec on hand-built files; the cross-codec tests live in Python.

use ob3d::{decode, encode, from_json, to_json, Category, Chunk, Float, Options, Tag};

/// FORM(36) OB3D VERT(24): one record, VERT_Position 1.0 2.0 3.0 as IEEESINGLE.
const VERT_FILE: [u8; 44] = [
    b'F', b'O', b'R', b'M', 0, 0, 0, 36, b'O', b'B', b'3', b'D', b'V', b'E', b'R', b'T', 0, 0, 0, 24, 0, 0, 0, 1, 0, 0, 0,
    1, 0, 1, 0, 0, 0x3f, 0x80, 0, 0, 0x40, 0, 0, 0, 0x40, 0x40, 0, 0,
];

#[test]
fn decodes_and_reencodes_a_vertex() {
    let doc = decode(&VERT_FILE, Options::default()).expect("valid");
    let Some(Chunk::Vert(vert)) = doc.chunks.first() else { panic!("not a VERT chunk") };
    let Some(Tag::VertPosition(p)) = vert.records[0].tags.first() else { panic!("not VERT_Position") };
    assert_eq!(p.position[2], Float::IeeeSingle(0x4040_0000));
    assert_eq!(p.position[2].value(), 3.0);
    assert_eq!(encode(&doc).expect("encodes"), VERT_FILE.to_vec());
    let text = to_json(&doc);
    assert_eq!(encode(&from_json(text.as_bytes()).expect("parses")).expect("encodes"), VERT_FILE.to_vec());
}

#[test]
fn a_count_bomb_is_too_large_at_once() {
    let bomb = [b'F', b'O', b'R', b'M', 0, 0, 0, 16, b'O', b'B', b'3', b'D', b'V', b'E', b'R', b'T', 0, 0, 0, 4, 0xff, 0xff, 0xff, 0xff];
    let err = decode(&bomb, Options::default()).expect_err("bomb");
    assert_eq!(err.category, Category::TooLarge);
    assert_eq!(err.offset, Some(24));
}

#[test]
fn every_truncation_is_an_error_and_never_a_panic() {
    for cut in 0..VERT_FILE.len() {
        assert!(decode(&VERT_FILE[..cut], Options::default()).is_err());
    }
}

#[test]
fn errors_read_as_the_other_codecs_write_them() {
    let err = decode(b"LIST\0\0\0\x04ILBM", Options::default()).expect_err("bad form");
    assert_eq!(err.to_string(), "bad-form at offset 0: not an OB3D file: it starts with LIST ILBM (/container)");
}

#[test]
fn extended_values_convert_to_the_nearest_double() {
    assert_eq!(ob3d::extended_to_f64(0x3FFF_0000, 0x8000_0000_0000_0000), 1.0);
    assert_eq!(ob3d::extended_to_f64(0x3FFF_0000, 0x4000_0000_0000_0000), 0.5);
    assert!(ob3d::extended_to_f64(0x7FFF_0000, 0).is_infinite());
    assert!(ob3d::extended_to_f64(0x7FFF_0000, 0xC000_0000_0000_0001).is_nan());
    assert_eq!(ob3d::extended_to_f64((16383 - 1074) << 16, 0x8000_0000_0000_0000), 5e-324);
}
