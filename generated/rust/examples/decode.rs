// Generated from schema/ob3d.yaml, schema version 1.32, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/runtime/rust/examples/decode.rs.
//! Decode a file and print its vertices.
//!
//! ```text
//! cargo run --example decode -- scene.ob3d
//! ```

use ob3d::{Chunk, Options, Tag};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: decode FILE.ob3d")?;
    let data = std::fs::read(&path)?;
    let doc = ob3d::decode(&data, Options::default())?;
    let mut n = 0;
    for chunk in &doc.chunks {
        let Chunk::Vert(vert) = chunk else { continue };
        for record in &vert.records {
            for tag in &record.tags {
                if let Tag::VertPosition(p) = tag {
                    let [x, y, z] = [p.position[0].value(), p.position[1].value(), p.position[2].value()];
                    println!("vertex {n}: {x} {y} {z}");
                }
            }
            n += 1;
        }
    }
    println!("{n} vertices in {path}");
    Ok(())
}
