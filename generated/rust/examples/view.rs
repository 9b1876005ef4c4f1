// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! Read a file through the zero-copy view (nothing decoded, nothing
//! allocated per record) and print the values of every VERT_Position tag,
//! line for line as the `decode` example prints them.
//!
//! ```text
//! cargo run --example view -- scene.ob3d
//! ```

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: view FILE")?;
    let data = std::fs::read(&path)?;
    let v = ob3d::view(&data)?;
    println!("{} chunks, checked", v.chunk_count());
    for chunk in v.chunks() {
        let Some(records) = chunk.vert_records() else { continue };
        for (i, record) in records.enumerate() {
            for tag in record.tags {
                if let ob3d::TagView::VertPosition(t) = tag {
                    let values: Vec<f64> = t.position.iter().map(|v| v.value()).collect();
                    println!("  record {i}: VERT_Position position {values:?}");
                }
            }
        }
    }
    Ok(())
}
