// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! Build a document in code and write it: a PREF chunk choosing
//! IEEEDOUBLE for COORFLOAT, and one VERT record with the tag VERT_Position.
//!
//! ```text
//! cargo run --example build -- out.ob3d
//! ```

use ob3d::{Chunk, Document, Encoding, Float, Latin1, PrefChunk, SmallList, Tag, VertChunk, VertPosition, VertRecord};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: build OUT")?;
    let value = |x: f64| Float::from_f64(x, Encoding::IeeeDouble).expect("every double is exact here");
    let tag = VertPosition { position: [value(1.0), value(-0.5), value(2.25)] };
    let record = VertRecord { tags: SmallList::from([Tag::VertPosition(tag)]) };
    let doc = Document {
        chunks: vec![
            Chunk::Pref(PrefChunk { prefs: Latin1(b"COORFLOAT=IEEEDOUBLE\n".to_vec()) }),
            Chunk::Vert(VertChunk { records: vec![record] }),
        ],
        ..Document::default()
    };
    let bytes = ob3d::encode(&doc)?;
    std::fs::write(&path, &bytes)?;
    println!("{} bytes written to {path}", bytes.len());
    Ok(())
}
