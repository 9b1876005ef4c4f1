// Generated from schema/ob3d.yaml, schema version 1.31, by ob3d generate v0.1.0; do not edit.
// Copied from generator/ob3dgen/runtime/rust/ob3d_rs.rs.
//! ob3d-rs: the Rust codec's command line.
//!
//! ```text
//! ob3d-rs decode FILE [--lenient]   OB3D-JSON on stdout
//! ob3d-rs encode FILE.json -o OUT   the file's bytes (OUT may be -)
//! ob3d-rs bench FILE decode|encode N  time N runs after a warm-up; JSON on stdout
//! ob3d-rs serve                     the conformance testee protocol (docs/conformance.md)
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

const MAX_FRAME: u32 = 1 << 30;

fn write_frame(out: &mut impl Write, status: u8, payload: &[u8]) -> std::io::Result<()> {
    let len = u32::try_from(payload.len() + 1).unwrap_or(u32::MAX);
    out.write_all(&len.to_le_bytes())?;
    out.write_all(&[status])?;
    out.write_all(payload)?;
    out.flush()
}

/// Frames of a little-endian u32 length, then an op byte and its payload:
/// `D` decode, `L` decode leniently, `E` encode OB3D-JSON.  Answers are an
/// `O` (ok), `F` (the error line) or `S` (skipped) byte and a payload.
fn serve() -> ExitCode {
    let mut input = std::io::stdin().lock();
    let mut output = std::io::stdout().lock();
    loop {
        let mut head = [0u8; 4];
        if input.read_exact(&mut head).is_err() {
            return ExitCode::SUCCESS;
        }
        let len = u32::from_le_bytes(head);
        if len == 0 || len > MAX_FRAME {
            return ExitCode::from(3);
        }
        let mut frame = vec![0u8; len as usize];
        if input.read_exact(&mut frame).is_err() {
            return ExitCode::from(3);
        }
        let (op, payload) = frame.split_first().map_or((0, &[][..]), |(op, rest)| (*op, rest));
        let answer = match op {
            b'D' | b'L' => {
                ob3d::decode(payload, ob3d::Options { lenient: op == b'L' }).map(|d| ob3d::to_json(&d).into_bytes())
            }
            b'E' => ob3d::from_json(payload).and_then(|d| ob3d::encode(&d)),
            _ => {
                if write_frame(&mut output, b'S', b"unknown op").is_err() {
                    return ExitCode::from(3);
                }
                continue;
            }
        };
        let written = match answer {
            Ok(bytes) => write_frame(&mut output, b'O', &bytes),
            Err(e) => write_frame(&mut output, b'F', e.to_string().as_bytes()),
        };
        if written.is_err() {
            return ExitCode::from(3);
        }
    }
}

fn peak_rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(0.0, |kib| kib / 1024.0)
}

/// Time `repeat` runs of one operation after one warm-up run; encoding times
/// `encode` of a document decoded beforehand (outside the timing).
fn bench(data: &[u8], op: &str, repeat: usize) -> ExitCode {
    let doc = if op == "encode" {
        match ob3d::decode(data, ob3d::Options::default()) {
            Ok(d) => Some(d),
            Err(e) => {
                eprintln!("{e}");
                return ExitCode::from(1);
            }
        }
    } else {
        None
    };
    let mut times = Vec::with_capacity(repeat);
    for r in 0..=repeat {
        let start = std::time::Instant::now();
        // The result is dropped after the clock stops, as C frees its document outside the timing.
        let (ok, spent) = match &doc {
            Some(d) => {
                let bytes = ob3d::encode(d);
                (bytes.is_ok(), start.elapsed().as_secs_f64())
            }
            None => {
                let decoded = ob3d::decode(data, ob3d::Options::default());
                (decoded.is_ok(), start.elapsed().as_secs_f64())
            }
        };
        if !ok {
            eprintln!("ob3d-rs: the benchmark input does not decode");
            return ExitCode::from(1);
        }
        if r > 0 {
            times.push(format!("{spent:.9}"));
        }
    }
    println!(
        "{{\"op\": \"{op}\", \"bytes\": {}, \"times\": [{}], \"peak_rss_mib\": {:.2}}}",
        data.len(),
        times.join(", "),
        peak_rss_mib()
    );
    ExitCode::SUCCESS
}

fn usage() -> ExitCode {
    eprintln!("usage: ob3d-rs decode FILE [--lenient]\n       ob3d-rs encode FILE.json -o OUT");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    if args.len() == 2 && args[1] == "serve" {
        return serve();
    }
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
        "bench" if args.len() == 5 => bench(&data, &args[3], args[4].parse().unwrap_or(5)),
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
