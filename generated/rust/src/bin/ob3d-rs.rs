// Generated from schema/ob3d.yaml, schema version 1.31, by ob3d generate v0.1.0; do not edit.
// Copied from generator/ob3dgen/runtime/rust/ob3d_rs.rs.
//! ob3d-rs: the Rust codec's command line.
//!
//! ```text
//! ob3d-rs decode FILE [--lenient]   OB3D-JSON on stdout
//! ob3d-rs encode FILE.json -o OUT   the file's bytes (OUT may be -)
//! ```
//!
//! Errors go to stderr as `category at offset N: message (path)`, exit 1.

use std::io::{Read, Write};
use std::process::ExitCode;

fn read(path: &str) -> std::io::Result<Vec<u8>> {
    let mut data = Vec::new();
    if path == "-" {
        std::io::stdin().read_to_end(&mut data)?;
    } else {
        data = std::fs::read(path)?;
    }
    Ok(data)
}

fn usage() -> ExitCode {
    eprintln!("usage: ob3d-rs decode FILE [--lenient]\n       ob3d-rs encode FILE.json -o OUT");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (Some(command), Some(path)) = (args.get(1), args.get(2)) else {
        return usage();
    };
    let data = match read(path) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("ob3d-rs: cannot read {path}: {e}");
            return ExitCode::from(2);
        }
    };
    match command.as_str() {
        "decode" => {
            let lenient = args.get(3).map(String::as_str) == Some("--lenient");
            match ob3d::decode(&data, ob3d::Options { lenient }) {
                Ok(doc) => {
                    let text = ob3d::to_json(&doc);
                    if std::io::stdout().write_all(text.as_bytes()).is_err() {
                        return ExitCode::from(2);
                    }
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("{e}");
                    ExitCode::from(1)
                }
            }
        }
        "encode" if args.len() == 5 && args[3] == "-o" => {
            let bytes = match ob3d::from_json(&data).and_then(|doc| ob3d::encode(&doc)) {
                Ok(b) => b,
                Err(e) => {
                    eprintln!("{e}");
                    return ExitCode::from(1);
                }
            };
            let written =
                if args[4] == "-" { std::io::stdout().write_all(&bytes) } else { std::fs::write(&args[4], &bytes) };
            if let Err(e) = written {
                eprintln!("ob3d-rs: cannot write {}: {e}", args[4]);
                return ExitCode::from(2);
            }
            ExitCode::SUCCESS
        }
        _ => usage(),
    }
}
