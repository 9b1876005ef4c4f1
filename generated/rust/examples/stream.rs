// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/examples/stream.rs.
//! Stream a large file: one record at a time, in memory that does not grow
//! with the file, counting the records of each chunk.
//!
//! ```text
//! cargo run --release --example stream -- big.ob3d
//! ```

use ob3d::{Item, Stream};
use std::collections::BTreeMap;
use std::io::BufReader;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args().nth(1).ok_or("usage: stream FILE.ob3d")?;
    let stream = Stream::new(BufReader::new(std::fs::File::open(&path)?))?;
    let mut records: BTreeMap<String, u64> = BTreeMap::new();
    for item in stream {
        if let Item::Record { record, .. } = item? {
            *records.entry(String::from_utf8_lossy(&record.chunk_id()).into_owned()).or_default() += 1;
        }
    }
    for (id, n) in records {
        println!("{id}: {n} records");
    }
    Ok(())
}
