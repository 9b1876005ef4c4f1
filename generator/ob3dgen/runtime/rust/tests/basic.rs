//! Tests of the Rust codec on hand-built files; the cross-codec tests live in Python.

use ob3d::{
    decode, encode, from_json, record_size, to_json, Category, Chunk, Float, Item, Options, Record, Settings, Stream, Tag,
    Writer,
};
use std::io::Cursor;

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

/// A PRIM chunk of three point-list records, the middle one of `big` points:
/// far larger than the stream's first window, so the window must grow.
fn prim_file(big: u32) -> Vec<u8> {
    let mut body = 3u32.to_be_bytes().to_vec();
    for i in 0..3u32 {
        let pts = if i == 1 { big } else { 3 };
        for v in [1, 0x0003_0000, pts] {
            body.extend_from_slice(&u32::to_be_bytes(v));
        }
        for k in 0..pts {
            body.extend_from_slice(&(k * 7 + i).to_be_bytes());
        }
    }
    let mut f = b"FORM".to_vec();
    f.extend_from_slice(&(body.len() as u32 + 12).to_be_bytes());
    f.extend_from_slice(b"OB3DPRIM");
    f.extend_from_slice(&(body.len() as u32).to_be_bytes());
    f.extend_from_slice(&body);
    f
}

#[test]
fn the_stream_grows_its_window_for_a_large_record() {
    let f = prim_file(300_000);
    let items: Vec<Item> = Stream::new(Cursor::new(&f)).expect("opens").collect::<Result<_, _>>().expect("valid");
    assert!(matches!(items[0], Item::Chunk { records: 3, chunk: None, .. }));
    let Item::Record { index: 1, offset: 48, record: Record::Prim(rec), .. } = &items[2] else { panic!("not the large record") };
    let Some(Tag::PrimPoints(p)) = rec.tags.first() else { panic!("not PRIM_Points") };
    assert_eq!(p.points.len(), 300_000);
    assert_eq!(p.points[299_999], 299_999 * 7 + 1);
    assert_eq!(items.len(), 4);
    // Cut inside the large record: the same error as whole decode.
    let mut cut = f[..f.len() - 1000].to_vec();
    let form = (cut.len() - 8) as u32;
    let chunk = (cut.len() - 20) as u32;
    cut[4..8].copy_from_slice(&form.to_be_bytes());
    cut[16..20].copy_from_slice(&chunk.to_be_bytes());
    let whole = decode(&cut, Options::default()).expect_err("cut");
    let streamed = Stream::new(Cursor::new(&cut)).expect("opens").find_map(Result::err).expect("an error");
    assert_eq!(streamed, whole);
}

#[test]
fn the_writer_declares_or_patches_sizes() {
    let doc = decode(&VERT_FILE, Options::default()).expect("valid");
    let Some(Chunk::Vert(vert)) = doc.chunks.first() else { panic!("not a VERT chunk") };
    let rec = Record::Vert(vert.records[0].clone());
    // A sink that cannot seek (a Vec is only Write): every size declared, from the size helpers.
    let size = record_size(&rec, &Settings::default()).expect("sized") as u32;
    assert_eq!(size, 20);
    let mut w = Writer::declared(Vec::new(), 4 + 8 + 4 + size, None).expect("opens");
    assert!(w.begin(*b"VERT", None, Some(24)).is_err());
    w.begin(*b"VERT", Some(1), Some(4 + size)).expect("begins");
    w.record(&rec).expect("writes");
    assert_eq!(w.record(&rec).expect_err("more than declared").category, Category::BadModel);
    w.end().expect("ends");
    assert_eq!(w.finish().expect("finishes"), VERT_FILE.to_vec());
    // A declared size the records do not fill.
    let mut w = Writer::declared(Vec::new(), 36, None).expect("opens");
    w.begin(*b"VERT", Some(1), Some(28)).expect("begins");
    w.record(&rec).expect("writes");
    assert!(w.end().expect_err("short").message.contains("24 bytes written, 28 declared"));
    // A seekable sink: sizes and counts patched.
    let mut w = Writer::new(Cursor::new(Vec::new()), None).expect("opens");
    w.begin(*b"VERT", None, None).expect("begins");
    w.record(&rec).expect("writes");
    w.end().expect("ends");
    assert_eq!(w.finish().expect("finishes").into_inner(), VERT_FILE.to_vec());
}

/// A sink that refuses every write, as a full disk would.
struct FullDisk;

impl std::io::Write for FullDisk {
    fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
        Err(std::io::Error::new(std::io::ErrorKind::Other, "no space left"))
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[test]
fn a_failing_sink_is_an_io_error_with_its_source() {
    use std::error::Error as _;
    let doc = decode(&VERT_FILE, Options::default()).expect("valid");
    let mut w = Writer::declared(FullDisk, 36, None).expect("opens");
    let Some(Chunk::Vert(vert)) = doc.chunks.first() else { panic!("not a VERT chunk") };
    let failed = w
        .begin(*b"VERT", Some(1), Some(24))
        .and_then(|()| w.record(&Record::Vert(vert.records[0].clone())))
        .and_then(|()| w.end())
        .and_then(|()| w.finish().map(|_| ()));
    let err = failed.expect_err("the sink refuses");
    assert_eq!(err.category, Category::IoError);
    assert_eq!(err.source().map(|s| s.to_string()), Some("no space left".to_string()));
}

#[test]
fn enums_and_flags_are_typed_values() {
    use ob3d::{DispViewStatusFlags, HierTypeEnum};
    // FORM(28) OB3D HIER(16): one record, HIER_Type 2 (HT_OBJECT in the source's table).
    let file = [
        b'F', b'O', b'R', b'M', 0, 0, 0, 28, b'O', b'B', b'3', b'D', b'H', b'I', b'E', b'R', 0, 0, 0, 16, 0, 0, 0, 1, 0, 0, 0,
        1, 0, 4, 0, 0, 0, 0, 0, 2,
    ];
    let doc = decode(&file, Options::default()).expect("valid");
    let Some(Chunk::Hier(hier)) = doc.chunks.first() else { panic!("not a HIER chunk") };
    let Some(Tag::HierType(t)) = hier.records[0].tags.first() else { panic!("not HIER_Type") };
    assert_eq!(t.type_, HierTypeEnum::HT_OBJECT);
    assert_eq!(t.type_.name(), Some("HT_OBJECT"));
    // 3 has no name in the table, and is kept as it is.
    assert_eq!(HierTypeEnum(3).name(), None);
    assert_eq!(format!("{:?} {:?}", HierTypeEnum(3), HierTypeEnum::HT_PATH), "HierTypeEnum(0x3) HierTypeEnum::HT_PATH");
    let status = DispViewStatusFlags::RAYTRACE | DispViewStatusFlags::PERSPECT;
    assert_eq!(status.0, 0x201);
    assert!(status.contains(DispViewStatusFlags::PERSPECT) && !status.contains(DispViewStatusFlags::RADIOSITY));
    assert_eq!(encode(&doc).expect("encodes"), file.to_vec());
}
