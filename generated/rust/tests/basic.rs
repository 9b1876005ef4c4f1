// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! Tests of the Rust codec on small files made from the schema's layouts
//! (generator/ob3dgen/ir/sample.py); the cross-codec tests live in Python.

use ob3d::{decode, encode, from_json, record_size, to_json, Category, Chunk, Options, Record, Settings, Writer};
use ob3d::{Item, Stream};
use std::io::Cursor;

/// FORM OB3D, one MACR chunk of one record: each field the simplest value its layout allows.
const SAMPLE: [u8; 32] = [
    0x46, 0x4f, 0x52, 0x4d, 0x00, 0x00, 0x00, 0x18, 0x4f, 0x42, 0x33, 0x44, 0x4d, 0x41, 0x43, 0x52, 0x00, 0x00, 0x00,
    0x0c, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
];
/// Where that record starts and how long it is.
const RECORD: std::ops::Range<usize> = 24..32;

#[test]
fn decodes_and_reencodes_the_sample() {
    let doc = decode(&SAMPLE, Options::default()).expect("valid");
    assert_eq!(doc.chunks.len(), 1);
    let Some(Chunk::Macr(c)) = doc.chunks.first() else { panic!("not a MACR chunk") };
    assert_eq!(c.records.len(), 1);
    assert_eq!(encode(&doc).expect("encodes"), SAMPLE.to_vec());
    let text = to_json(&doc);
    assert_eq!(encode(&from_json(text.as_bytes()).expect("parses")).expect("encodes"), SAMPLE.to_vec());
}

#[test]
fn a_count_bomb_is_too_large_at_once() {
    // a record count of 4294967295 and no bytes for a record of at least 8
    let bomb = [
        0x46, 0x4f, 0x52, 0x4d, 0x00, 0x00, 0x00, 0x10, 0x4f, 0x42, 0x33, 0x44, 0x4d, 0x41, 0x43, 0x52, 0x00, 0x00,
        0x00, 0x04, 0xff, 0xff, 0xff, 0xff,
    ];
    let err = decode(&bomb, Options::default()).expect_err("bomb");
    assert_eq!(err.category, Category::TooLarge);
}

#[test]
fn the_view_reads_the_sample_as_decode_does() {
    let doc = decode(&SAMPLE, Options::default()).expect("valid");
    let view = ob3d::view(&SAMPLE).expect("valid");
    assert_eq!(view.digest(), ob3d::digest_of(&doc));
    let chunks: Vec<_> = view.chunks().collect();
    assert_eq!(chunks.len(), 1);
    assert_eq!((&chunks[0].id, chunks[0].count), (b"MACR", 1));
    assert_eq!(chunks[0].macr_records().map(Iterator::count), Some(1));
    // and meets each truncation's error where decode does
    for cut in 0..SAMPLE.len() {
        assert_eq!(ob3d::view(&SAMPLE[..cut]).err(), decode(&SAMPLE[..cut], Options::default()).err());
    }
}

#[test]
fn every_truncation_is_an_error_and_never_a_panic() {
    for cut in 0..SAMPLE.len() {
        assert!(decode(&SAMPLE[..cut], Options::default()).is_err());
    }
}

#[test]
fn another_form_is_bad_form_at_offset_zero() {
    let err = decode(b"LIST\0\0\0\x04ILBM", Options::default()).expect_err("bad form");
    assert_eq!(err.category, Category::BadForm);
    assert!(err.to_string().starts_with("bad-form at offset 0: "), "{err}");
}

#[test]
fn extended_values_convert_to_the_nearest_double() {
    assert_eq!(ob3d::extended_to_f64(0x3FFF_0000, 0x8000_0000_0000_0000), 1.0);
    assert_eq!(ob3d::extended_to_f64(0x3FFF_0000, 0x4000_0000_0000_0000), 0.5);
    assert!(ob3d::extended_to_f64(0x7FFF_0000, 0).is_infinite());
    assert!(ob3d::extended_to_f64(0x7FFF_0000, 0xC000_0000_0000_0001).is_nan());
    assert_eq!(ob3d::extended_to_f64((16383 - 1074) << 16, 0x8000_0000_0000_0000), 5e-324);
}

/// A PRIM chunk of three records, the middle one's points of `n` elements:
/// far larger than the stream's first window, so the window must grow.
fn big_file(n: u32) -> Vec<u8> {
    let small = [
        0x00, 0x00, 0x00, 0x01, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
        0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    ];
    let mut head = vec![0x00, 0x00, 0x00, 0x01, 0x00, 0x03, 0x00, 0x00, 0x00, 0x04, 0x93, 0xe0];
    // its length field holds n
    head[8..12].copy_from_slice(&n.to_be_bytes()[0..]);
    let mut body = vec![0x00, 0x00, 0x00, 0x03];
    body.extend_from_slice(&small);
    body.extend_from_slice(&head);
    body.resize(body.len() + n as usize * 4, 0);
    body.extend_from_slice(&[]);
    body.extend_from_slice(&small);
    let pad = body.len() % 2;
    let mut f = b"FORM".to_vec();
    f.extend_from_slice(&((body.len() + pad) as u32 + 12).to_be_bytes());
    f.extend_from_slice(&[0x4f, 0x42, 0x33, 0x44, 0x50, 0x52, 0x49, 0x4d]);
    f.extend_from_slice(&(body.len() as u32).to_be_bytes());
    f.extend_from_slice(&body);
    f.resize(f.len() + pad, 0);
    f
}

#[test]
fn the_stream_grows_its_window_for_a_large_record() {
    let f = big_file(300_000);
    let whole = decode(&f, Options::default()).expect("valid");
    let items: Vec<Item> = Stream::new(Cursor::new(&f)).expect("opens").collect::<Result<_, _>>().expect("valid");
    assert!(matches!(items[0], Item::Chunk { records: 3, chunk: None, .. }));
    let Item::Record { index: 1, offset: 48, record: Record::Prim(rec), .. } = &items[2] else {
        panic!("not the large record")
    };
    let Some(ob3d::Tag::PrimPoints(t)) = rec.tags.first() else { panic!("not PRIM_Points") };
    assert_eq!(t.points.len(), 300_000);
    assert_eq!(items.len(), 4);
    assert_eq!(whole.chunks.len(), 1);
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
    let doc = decode(&SAMPLE, Options::default()).expect("valid");
    let Some(Chunk::Macr(c)) = doc.chunks.first() else { panic!("not a MACR chunk") };
    let rec = Record::Macr(c.records[0].clone());
    let id = [0x4d, 0x41, 0x43, 0x52];
    // A sink that cannot seek (a Vec is only Write): every size declared, from the size helpers.
    let size = record_size(&rec, &Settings::default()).expect("sized") as u32;
    assert_eq!(size as usize, RECORD.len());
    let chunk = 4 + size;
    let form = 4 + 8 + chunk + chunk % 2;
    let mut w = Writer::declared(Vec::new(), form, None).expect("opens");
    w.begin(id, Some(1), Some(chunk)).expect("begins");
    w.record(&rec).expect("writes");
    assert_eq!(w.record(&rec).expect_err("more than declared").category, Category::BadModel);
    w.end().expect("ends");
    assert_eq!(w.finish().expect("finishes"), SAMPLE.to_vec());
    // A declared size the records do not fill.
    let mut w = Writer::declared(Vec::new(), form + 4, None).expect("opens");
    w.begin(id, Some(1), Some(chunk + 4)).expect("begins");
    w.record(&rec).expect("writes");
    let short = w.end().expect_err("short").message;
    assert!(short.contains(&format!("{chunk} bytes written, {} declared", chunk + 4)), "{short}");
    // A seekable sink: sizes and counts patched.
    let mut w = Writer::new(std::io::Cursor::new(Vec::new()), None).expect("opens");
    w.begin(id, None, None).expect("begins");
    w.record(&rec).expect("writes");
    w.end().expect("ends");
    assert_eq!(w.finish().expect("finishes").into_inner(), SAMPLE.to_vec());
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
    let doc = decode(&SAMPLE, Options::default()).expect("valid");
    let Some(Chunk::Macr(c)) = doc.chunks.first() else { panic!("not a MACR chunk") };
    let rec = Record::Macr(c.records[0].clone());
    let mut w = Writer::declared(FullDisk, SAMPLE.len() as u32 - 8, None).expect("opens");
    let failed = w
        .begin([0x4d, 0x41, 0x43, 0x52], Some(1), Some(4 + RECORD.len() as u32))
        .and_then(|()| w.record(&rec))
        .and_then(|()| w.end())
        .and_then(|()| w.finish().map(|_| ()));
    let err = failed.expect_err("the sink refuses");
    assert_eq!(err.category, Category::IoError);
    assert_eq!(err.source().map(|s| s.to_string()), Some("no space left".to_string()));
}

#[test]
fn flags_ob3d_interpolation_is_a_typed_value() {
    use ob3d::Ob3dInterpolationFlags;
    let first = Ob3dInterpolationFlags::PVSPLINE;
    assert_eq!(first.0, 8);
    assert_eq!(first.name(), Some("PVSPLINE"));
    // 16 has no name in the schema, and is kept as it is
    assert_eq!(Ob3dInterpolationFlags(16).name(), None);
}

#[test]
fn enum_hier_type_is_a_typed_value() {
    use ob3d::HierTypeEnum;
    let first = HierTypeEnum::HT_EMPTY;
    assert_eq!(first.0, 0);
    assert_eq!(first.name(), Some("HT_EMPTY"));
    // 11 has no name in the schema, and is kept as it is
    assert_eq!(HierTypeEnum(11).name(), None);
}

#[test]
fn flags_hier_hier_status_is_a_typed_value() {
    use ob3d::HierStatusFlags;
    let first = HierStatusFlags::HEEDGES;
    assert_eq!(first.0, 32768);
    assert_eq!(first.name(), Some("HEEDGES"));
    // 128 has no name in the schema, and is kept as it is
    assert_eq!(HierStatusFlags(128).name(), None);
}

#[test]
fn enum_hier_lamp_type_is_a_typed_value() {
    use ob3d::HierLampTypeEnum;
    let first = HierLampTypeEnum::DIRECTIONAL;
    assert_eq!(first.0, 0);
    assert_eq!(first.name(), Some("DIRECTIONAL"));
    // 5 has no name in the schema, and is kept as it is
    assert_eq!(HierLampTypeEnum(5).name(), None);
}

#[test]
fn flags_disp_view_status_is_a_typed_value() {
    use ob3d::DispViewStatusFlags;
    let first = DispViewStatusFlags::VOLUMERENDER;
    assert_eq!(first.0, 2048);
    assert_eq!(first.name(), Some("VOLUMERENDER"));
    // 4096 has no name in the schema, and is kept as it is
    assert_eq!(DispViewStatusFlags(4096).name(), None);
}

#[test]
fn flags_txtr_render_type_is_a_typed_value() {
    use ob3d::TxtrRenderTypeFlags;
    let first = TxtrRenderTypeFlags::TXTR_SOLIDSHADING;
    assert_eq!(first.0, 1);
    assert_eq!(first.name(), Some("TXTR_SOLIDSHADING"));
    // 128 has no name in the schema, and is kept as it is
    assert_eq!(TxtrRenderTypeFlags(128).name(), None);
}

#[test]
fn enum_prim_poly_smoothing_is_a_typed_value() {
    use ob3d::PrimPolySmoothingEnum;
    let first = PrimPolySmoothingEnum::NONE;
    assert_eq!(first.0, 0);
    assert_eq!(first.name(), Some("NONE"));
    // 2 has no name in the schema, and is kept as it is
    assert_eq!(PrimPolySmoothingEnum(2).name(), None);
}

#[test]
fn enum_prim_revolution_axis_is_a_typed_value() {
    use ob3d::PrimRevolutionAxisEnum;
    let first = PrimRevolutionAxisEnum::X;
    assert_eq!(first.0, 0);
    assert_eq!(first.name(), Some("X"));
    // 3 has no name in the schema, and is kept as it is
    assert_eq!(PrimRevolutionAxisEnum(3).name(), None);
}

#[test]
fn enum_sbas_basis_number_is_a_typed_value() {
    use ob3d::SbasBasisNumberEnum;
    let first = SbasBasisNumberEnum::BEZIER;
    assert_eq!(first.0, 0);
    assert_eq!(first.name(), Some("BEZIER"));
    // 3 has no name in the schema, and is kept as it is
    assert_eq!(SbasBasisNumberEnum(3).name(), None);
}

/// The model's memory (RustCode.INLINE_BYTES in the generator): a tag of at
/// most 48 bytes of data is held in the Tag itself, a float takes 16 bytes
/// (its rare text variant is boxed), and a list of one tag is no larger than
/// the tag. A whole-document decode makes one of these per element of a file.
#[test]
fn the_model_stays_small() {
    use std::mem::size_of;
    assert_eq!(size_of::<ob3d::Float>(), 16);
    assert!(size_of::<ob3d::Tag>() <= 56, "Tag is {} bytes", size_of::<ob3d::Tag>());
    assert!(size_of::<ob3d::SmallList<ob3d::Tag>>() <= size_of::<ob3d::Tag>().max(32));
    assert_eq!(size_of::<ob3d::SmallArray<u32, 11>>(), 48);
    assert_eq!(size_of::<ob3d::SmallArray<u16, 23>>(), 48);
    assert_eq!(size_of::<ob3d::SmallArray<u8, 46>>(), 48);
}

#[test]
fn a_small_list_is_a_list_however_it_holds_its_items() {
    use ob3d::SmallList;
    let mut list = SmallList::new();
    assert!(list.is_empty());
    list.push("a");
    assert_eq!(list.as_slice(), ["a"]);
    list.push("b");
    list.insert(0, "z");
    assert_eq!(list.as_slice(), ["z", "a", "b"]);
    assert_eq!(list.remove(1), "a");
    assert_eq!(list.pop(), Some("b"));
    assert_eq!(list, SmallList::from(vec!["z"]));
    list.extend(["c", "d", "e"]);
    list.retain(|s| *s != "d");
    assert_eq!(list.iter().copied().collect::<Vec<_>>(), ["z", "c", "e"]);
    list.truncate(1);
    assert_eq!(list, SmallList::from(["z"]));
    list[0] = "y";
    assert_eq!(list.clone().into_vec(), ["y"]);
    assert_eq!(format!("{list:?}"), r#"["y"]"#);
    list.clear();
    assert_eq!(list, SmallList::default());
    assert_eq!(SmallList::<u8>::with_capacity(4), SmallList::from(Vec::new()));
    assert_eq!((0..5).collect::<SmallList<u8>>().len(), 5);
}

#[test]
fn a_small_array_moves_to_the_heap_past_its_inline_items() {
    use ob3d::SmallArray;
    let mut a: SmallArray<u32, 11> = (0..11).collect();
    let inline = a.clone();
    a.push(11);
    assert_eq!(a.len(), 12);
    assert_eq!(a.as_slice(), (0..12).collect::<Vec<u32>>());
    // the same items compare equal whether held in place or on the heap
    let mut heap = a.clone();
    heap[0] = 0;
    assert_ne!(heap, inline);
    let mut shorter: SmallArray<u32, 11> = SmallArray::new();
    shorter.extend(heap.iter().copied().take(11));
    assert_eq!(shorter, inline);
    let spilled: SmallArray<u32, 11> = heap.into_vec().into_iter().take(11).collect::<Vec<u32>>().into();
    assert_eq!(spilled, inline);
    let long: SmallArray<u32, 11> = SmallArray::from((0..40).collect::<Vec<u32>>());
    assert_eq!(long.iter().sum::<u32>(), 780);
    assert_eq!(long.clone().into_vec().len(), 40);
    a[0] = 99;
    assert_eq!(a.first(), Some(&99));
    assert_eq!(format!("{:?}", SmallArray::<u16, 23>::from([1, 2])), "[1, 2]");
}
