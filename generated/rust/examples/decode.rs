// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! Decode a file and print what it holds: each chunk's ID and records, and
//! the values of every VERT_Position tag.
//!
//! ```text
//! cargo run --example decode -- scene.ob3d
//! ```

use ob3d::{Chunk, Options, Tag};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: decode FILE")?;
    let data = std::fs::read(&path)?;
    let doc = ob3d::decode(&data, Options::default())?;
    for chunk in &doc.chunks {
        match chunk {
            Chunk::Pref(_) => println!("PREF"),
            Chunk::Macr(c) => {
                println!("MACR: {} records", c.records.len());
            }
            Chunk::Sbas(c) => {
                println!("SBAS: {} records", c.records.len());
            }
            Chunk::Trgb(c) => {
                println!("TRGB: {} records", c.records.len());
            }
            Chunk::Vert(c) => {
                println!("VERT: {} records", c.records.len());
                for (i, record) in c.records.iter().enumerate() {
                    for tag in &record.tags {
                        if let Tag::VertPosition(t) = tag {
                            let values: Vec<f64> = t.position.iter().map(|v| v.value()).collect();
                            println!("  record {i}: VERT_Position position {values:?}");
                        }
                    }
                }
            }
            Chunk::Edge(c) => {
                println!("EDGE: {} records", c.records.len());
            }
            Chunk::Spln(c) => {
                println!("SPLN: {} records", c.records.len());
            }
            Chunk::Prim(c) => {
                println!("PRIM: {} records", c.records.len());
            }
            Chunk::Hier(c) => {
                println!("HIER: {} records", c.records.len());
            }
            Chunk::Attr(c) => {
                println!("ATTR: {} records", c.records.len());
            }
            Chunk::Txtr(c) => {
                println!("TXTR: {} records", c.records.len());
            }
            Chunk::Back(_) => println!("BACK"),
            Chunk::Obsv(c) => {
                println!("OBSV: {} records", c.records.len());
            }
            Chunk::Disp(c) => {
                println!("DISP: {} records", c.records.len());
            }
            Chunk::Raw(raw) => {
                println!("{}: {} bytes kept as they are", String::from_utf8_lossy(&raw.id), raw.data.len())
            }
            _ => println!("a chunk this example does not know"),
        }
    }
    Ok(())
}
