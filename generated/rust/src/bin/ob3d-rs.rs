// Generated from schema/ob3d.yaml, schema version 1.31, by ob3d generate v0.1.0; do not edit.
// Copied from generator/ob3dgen/runtime/rust/ob3d_rs.rs.
//! ob3d-rs: the Rust codec's command line.
//!
//! ```text
//! ob3d-rs decode FILE [--lenient]   OB3D-JSON on stdout
//! ob3d-rs encode FILE.json -o OUT   the file's bytes (OUT may be -)
//! ob3d-rs stream FILE               OB3D-JSON on stdout, decoded one record at a time
//! ob3d-rs restream IN OUT           stream IN through the streaming encoder into OUT
//!                                   (OUT may be -: sizes are then declared, not patched)
//! ob3d-rs bench FILE decode|encode|stream|restream N
//!                                   time N runs after a warm-up; JSON on stdout
//!                                   (restream writes FILE.copy)
//! ob3d-rs serve                     the conformance testee protocol (docs/conformance.md)
//! ```
//!
//! Errors go to stderr as `category at offset N: message (path)`, exit 1.

use std::io::{Read, Seek, Write};
use std::process::ExitCode;

use ob3d::{Item, JsonAssembler, Stream, Writer};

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

/// The same OB3D-JSON text as `decode`, from a stream's items; it goes out
/// as it grows, so that memory stays bounded.
fn stream_json<R: Read + Seek>(stream: Stream<R>, out: &mut impl Write) -> Result<(), ob3d::Error> {
    let mut json = JsonAssembler::new();
    let mut text = String::with_capacity(1 << 17);
    let io_error = |e: std::io::Error| cannot("write the text", e);
    for item in stream {
        json.item(&mut text, &item?);
        if text.len() > 1 << 16 {
            out.write_all(text.as_bytes()).map_err(io_error)?;
            text.clear();
        }
    }
    json.finish(&mut text);
    out.write_all(text.as_bytes()).map_err(io_error)
}

/// Write each item of a stream again as it comes.
fn restream<R: Read + Seek, W: Write>(stream: Stream<R>, mut w: Writer<W>, declare: bool) -> Result<W, ob3d::Error> {
    let mut open = false;
    for item in stream {
        match item? {
            Item::Chunk { id, size, records, chunk, .. } => {
                if open {
                    w.end()?;
                }
                open = chunk.is_none();
                match chunk {
                    Some(c) => w.chunk(&c)?,
                    None if declare => w.begin(id, Some(records), Some(size))?,
                    None => w.begin(id, None, None)?,
                }
            }
            Item::Record { record, .. } => w.record(&record)?,
        }
    }
    if open {
        w.end()?;
    }
    w.finish()
}

/// Standard input, spooled: a pipe cannot seek.
fn stdin_stream() -> Result<Stream<ob3d::Spool>, ob3d::Error> {
    Stream::spooled(std::io::stdin().lock())
}

fn cannot(what: &str, e: std::io::Error) -> ob3d::Error {
    ob3d::Error {
        category: ob3d::Category::BadModel,
        offset: None,
        location: "/".into(),
        path: String::new(),
        message: format!("cannot {what}: {e}"),
    }
}

fn restream_command(input: &str, output: &str) -> Result<(), ob3d::Error> {
    if input == "-" {
        return write_out(stdin_stream()?, output);
    }
    let f = std::fs::File::open(input).map_err(|e| cannot("read the input", e))?;
    write_out(Stream::new(std::io::BufReader::new(f))?, output)
}

/// A seekable output gets its sizes patched; standard output the sizes the input declares.
fn write_out<R: Read + Seek>(st: Stream<R>, output: &str) -> Result<(), ob3d::Error> {
    let settings = *st.settings();
    if output == "-" {
        let w = Writer::declared(std::io::stdout().lock(), st.form_size(), Some(settings))?;
        restream(st, w, true)?.flush().map_err(|e| cannot("write the output", e))
    } else {
        let f = std::fs::File::create(output).map_err(|e| cannot("write the output", e))?;
        let w = Writer::new(std::io::BufWriter::new(f), Some(settings))?;
        restream(st, w, false)?.flush().map_err(|e| cannot("write the output", e))
    }
}

/// Frames of a little-endian u32 length, then an op byte and its payload:
/// `D` decode, `L` decode leniently, `S` decode one record at a time, `E`
/// encode OB3D-JSON.  Answers are an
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
            b'S' => {
                let mut text = Vec::new();
                Stream::new(std::io::Cursor::new(payload)).and_then(|st| stream_json(st, &mut text)).map(|()| text)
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

/// Time streaming decodes that visit every item (op `stream`), or streaming
/// decodes into the streaming encoder writing FILE.copy (op `restream`); the
/// file is read through the stream, never whole, so peak memory is the stream's own.
fn bench_stream(path: &str, op: &str, repeat: usize) -> ExitCode {
    let copy = format!("{path}.copy");
    let mut times = Vec::with_capacity(repeat);
    for r in 0..=repeat {
        let start = std::time::Instant::now();
        let done = if op == "stream" {
            std::fs::File::open(path)
                .map_err(|e| cannot("read the input", e))
                .and_then(|f| Stream::new(std::io::BufReader::new(f)))
                .and_then(|mut st| st.try_for_each(|item| item.map(|_| ())))
        } else {
            restream_command(path, &copy)
        };
        let spent = start.elapsed().as_secs_f64();
        if let Err(e) = done {
            eprintln!("{e}");
            return ExitCode::from(1);
        }
        if r > 0 {
            times.push(format!("{spent:.9}"));
        }
    }
    println!("{{\"op\": \"{op}\", \"times\": [{}], \"peak_rss_mib\": {:.2}}}", times.join(", "), peak_rss_mib());
    ExitCode::SUCCESS
}

fn report(result: Result<(), ob3d::Error>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(1)
        }
    }
}

fn usage() -> ExitCode {
    eprintln!(
        "usage: ob3d-rs decode FILE [--lenient]\n       ob3d-rs encode FILE.json -o OUT\n       ob3d-rs stream FILE\n       \
         ob3d-rs restream IN OUT\n       ob3d-rs bench FILE decode|encode|stream|restream N"
    );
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
    match (command.as_str(), args.len()) {
        ("stream", 3) => {
            let mut out = std::io::stdout().lock();
            return report(if path == "-" {
                stdin_stream().and_then(|st| stream_json(st, &mut out))
            } else {
                match std::fs::File::open(path) {
                    Ok(f) => Stream::new(std::io::BufReader::new(f)).and_then(|st| stream_json(st, &mut out)),
                    Err(e) => {
                        eprintln!("ob3d-rs: cannot read {path}: {e}");
                        return ExitCode::from(2);
                    }
                }
            });
        }
        ("restream", 4) => return report(restream_command(path, &args[3])),
        ("bench", 5) if args[3] == "stream" || args[3] == "restream" => {
            return bench_stream(path, &args[3], args[4].parse().unwrap_or(5));
        }
        _ => {}
    }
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
