// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/ob3d_rs.rs.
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
//! FILE, IN and OUT may be `-` for standard input or output.  Errors go to
//! stderr as one line: `category at offset N: message (path)` and exit 1 for a
//! file or document that is not valid; `io-error at PATH: cannot read: ...`
//! with the system's words and exit 2 for a file that cannot be read or
//! written; a usage message and exit 2 for bad arguments (docs/cli.md).  An
//! output file appears only when the command succeeds.

use std::fs::File;
use std::io::{Read, Seek, SeekFrom, Write};
use std::process::ExitCode;

use ob3d::{Item, JsonAssembler, Stream, Writer};

const EXIT_INVALID: u8 = 1;
const EXIT_USAGE: u8 = 2;

/// A read or write the system refused, and the line that says so.
struct IoFailure {
    line: String,
    /// Standard output's reader went away: that ends the program quietly, as a Unix tool
    /// ends by SIGPIPE (which Rust programs ignore, so the write says EPIPE instead).
    closed_pipe: bool,
}

impl IoFailure {
    fn new(path: &str, verb: &str, e: std::io::Error) -> IoFailure {
        let closed_pipe = path == "-" && e.kind() == std::io::ErrorKind::BrokenPipe;
        IoFailure { line: ob3d::Error::io(path, verb, e).to_string(), closed_pipe }
    }

    fn report(&self) -> ExitCode {
        if self.closed_pipe {
            return ExitCode::SUCCESS;
        }
        eprintln!("{}", self.line);
        ExitCode::from(EXIT_USAGE)
    }
}

/// Text to standard output, its error the io-error line (print! would panic).
fn say(text: &str) -> ExitCode {
    match write_stdout(text) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => failure.report(),
    }
}

/// `text` to standard output, or what stopped it (a closed pipe among them).
fn write_stdout(text: &str) -> Result<(), IoFailure> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes()).and_then(|()| out.flush()).map_err(|e| IoFailure::new("-", "write", e))
}

/// A codec error's line and exit status: 2 for an io-error (a write that failed, the
/// input that could not be read), 1 for a file or document that is not valid.
fn failed(e: &ob3d::Error) -> ExitCode {
    if e.category == ob3d::Category::IoError {
        if let Some(io) = &e.io {
            return IoFailure {
                line: e.to_string(),
                closed_pipe: e.location == "-" && io.kind() == std::io::ErrorKind::BrokenPipe,
            }
            .report();
        }
        eprintln!("{e}");
        return ExitCode::from(EXIT_USAGE);
    }
    eprintln!("{e}");
    ExitCode::from(EXIT_INVALID)
}

/// The file, opened; a directory opens but fails its first read, which gives the system's words.
fn open_input(path: &str) -> Result<File, IoFailure> {
    let fail = |e: std::io::Error| IoFailure::new(path, "read", e);
    let mut f = File::open(path).map_err(fail)?;
    if f.metadata().map_err(fail)?.is_dir() {
        f.read(&mut [0u8; 1]).map_err(fail)?;
        f.seek(SeekFrom::Start(0)).map_err(fail)?;
    }
    Ok(f)
}

fn read(path: &str) -> Result<Vec<u8>, IoFailure> {
    let mut data = Vec::new();
    let done =
        if path == "-" { std::io::stdin().read_to_end(&mut data) } else { open_input(path)?.read_to_end(&mut data) };
    done.map_err(|e| IoFailure::new(path, "read", e))?;
    Ok(data)
}

/// An output that appears only if the command succeeds: a temporary file
/// beside the target, renamed over it by `finish`, removed when dropped unfinished.
/// A symbolic link stays a link: the file it names is replaced. What is not a
/// regular file of one name (a device such as /dev/null, a FIFO, a socket, a file
/// with hard links) is opened and written through, as cp and gzip do: replacing it
/// would put a new regular file in its place.
struct Output {
    path: String,
    /// The file `tmp` replaces: `path`, or what its links lead to.
    target: std::path::PathBuf,
    /// Empty when written through.
    tmp: String,
    file: Option<File>,
}

/// Whether a path is to be written through rather than replaced.
fn written_through(path: &str) -> bool {
    match std::fs::metadata(path) {
        Ok(m) => !m.is_file() || links(&m) > 1,
        Err(_) => false,
    }
}

#[cfg(unix)]
fn links(m: &std::fs::Metadata) -> u64 {
    std::os::unix::fs::MetadataExt::nlink(m)
}

#[cfg(not(unix))]
fn links(_: &std::fs::Metadata) -> u64 {
    1
}

/// Where a chain of symbolic links from `path` ends (the last name, which may not exist yet).
fn link_target(path: &str) -> std::path::PathBuf {
    let mut at = std::path::PathBuf::from(path);
    for _ in 0..40 {
        match std::fs::read_link(&at) {
            Ok(next) => at = at.parent().map_or(next.clone(), |dir| dir.join(&next)),
            Err(_) => break,
        }
    }
    at
}

impl Output {
    fn create(path: &str) -> Result<Output, IoFailure> {
        let fail = |e: std::io::Error| IoFailure::new(path, "write", e);
        if written_through(path) {
            let file = std::fs::OpenOptions::new().write(true).truncate(true).open(path).map_err(fail)?;
            return Ok(Output { path: path.to_string(), target: path.into(), tmp: String::new(), file: Some(file) });
        }
        let target = link_target(path);
        let tmp = format!("{}.part.{}", target.display(), std::process::id());
        let file = std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp).map_err(fail)?;
        Ok(Output { path: path.to_string(), target, tmp, file: Some(file) })
    }

    fn finish(mut self) -> Result<(), IoFailure> {
        let fail = |e: std::io::Error| IoFailure::new(&self.path, "write", e);
        if let Some(mut f) = self.file.take() {
            if self.tmp.is_empty() {
                return f.flush().map_err(fail);
            }
            f.sync_all().map_err(fail)?;
        }
        std::fs::rename(&self.tmp, &self.target).map_err(fail)
    }
}

impl Drop for Output {
    fn drop(&mut self) {
        // unfinished, or finishing failed: leave nothing behind
        if !self.tmp.is_empty() {
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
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
    let io_error = |e: std::io::Error| ob3d::Error::io("-", "write", e);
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

fn restream_command(input: &str, output: &str) -> ExitCode {
    let done = if input == "-" {
        stdin_stream().and_then(|st| write_out(st, output))
    } else {
        match open_input(input) {
            Ok(f) => Stream::new(std::io::BufReader::new(f)).and_then(|st| write_out(st, output)),
            Err(e) => return e.report(),
        }
    };
    match done {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) => e.report(),
        Err(e) => failed(&e),
    }
}

/// The writer's io-error as the CLI's line for the output it was writing; any other error as it is.
fn sink_failure(output: &str, e: ob3d::Error) -> Result<IoFailure, ob3d::Error> {
    match &e.io {
        Some(io) if e.category == ob3d::Category::IoError => {
            Ok(IoFailure::new(output, "write", std::io::Error::new(io.kind(), io.to_string())))
        }
        _ => Err(e),
    }
}

/// A seekable output gets its sizes patched; standard output the sizes the input declares.
fn write_out<R: Read + Seek>(st: Stream<R>, output: &str) -> Result<Result<(), IoFailure>, ob3d::Error> {
    let settings = *st.settings();
    if output == "-" {
        let w = Writer::declared(std::io::stdout().lock(), st.form_size(), Some(settings))?;
        return match restream(st, w, true) {
            Ok(mut out) => Ok(out.flush().map_err(|e| IoFailure::new(output, "write", e))),
            Err(e) => sink_failure(output, e).map(Err),
        };
    }
    let mut out = match Output::create(output) {
        Ok(o) => o,
        Err(e) => return Ok(Err(e)),
    };
    let Some(f) = out.file.take() else { return Ok(Ok(())) };
    if out.tmp.is_empty() && !f.metadata().is_ok_and(|m| m.is_file()) {
        // written through a FIFO or a device, which cannot seek: the sizes the input declares
        let w = Writer::declared(std::io::BufWriter::new(f), st.form_size(), Some(settings))?;
        return match restream(st, w, true) {
            Ok(done) => Ok(done.into_inner().map(drop).map_err(|e| IoFailure::new(output, "write", e.into_error()))),
            Err(e) => sink_failure(output, e).map(Err),
        };
    }
    let w = Writer::new(std::io::BufWriter::new(f), Some(settings))?;
    let written = match restream(st, w, false) {
        Ok(done) => done.into_inner().map_err(|e| IoFailure::new(output, "write", e.into_error())),
        Err(e) => return sink_failure(output, e).map(Err),
    };
    Ok(written.and_then(|f| {
        out.file = Some(f);
        out.finish()
    }))
}

/// Frames of a little-endian u32 length, then an op byte and its payload:
/// `D` decode, `L` decode leniently, `S` decode one record at a time, `R`
/// decode and write again one record at a time, `V` validate, `Z` through the zero-copy view, `E` encode OB3D-JSON.  Answers are an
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
        if op == b'Z' {
            // the zero-copy view: decode's error line, or decode's text when the
            // view read every value as decode did (their digests agree)
            let (status, text) = match ob3d::view(payload) {
                Err(e) => (b'F', e.to_string().into_bytes()),
                Ok(v) => match ob3d::decode(payload, ob3d::Options::default()) {
                    Err(_) => (b'F', b"the view read a file decode refuses".to_vec()),
                    Ok(d) if ob3d::digest_of(&d) != v.digest() => {
                        (b'F', b"the view's values differ from decode's".to_vec())
                    }
                    Ok(d) => (b'O', ob3d::to_json(&d).into_bytes()),
                },
            };
            if let Err(e) = write_frame(&mut output, status, &text) {
                return IoFailure::new("-", "write", e).report();
            }
            continue;
        }
        let answer = match op {
            b'D' | b'L' => {
                ob3d::decode(payload, ob3d::Options { lenient: op == b'L' }).map(|d| ob3d::to_json(&d).into_bytes())
            }
            b'S' => {
                let mut text = Vec::new();
                Stream::new(std::io::Cursor::new(payload)).and_then(|st| stream_json(st, &mut text)).map(|()| text)
            }
            b'R' => Stream::new(std::io::Cursor::new(payload)).and_then(|st| {
                // into memory, which seeks: the sizes are patched
                let w = Writer::new(std::io::Cursor::new(Vec::new()), Some(*st.settings()))?;
                restream(st, w, false).map(std::io::Cursor::into_inner)
            }),
            b'E' => ob3d::from_json(payload).and_then(|d| ob3d::encode(&d)),
            b'V' => ob3d::decode(payload, ob3d::Options::default())
                .map(|d| ob3d::validate(&d).iter().map(|f| format!("{f}\n")).collect::<String>().into_bytes()),
            _ => {
                if let Err(e) = write_frame(&mut output, b'S', b"unknown op") {
                    return IoFailure::new("-", "write", e).report();
                }
                continue;
            }
        };
        let written = match answer {
            Ok(bytes) => write_frame(&mut output, b'O', &bytes),
            Err(e) => write_frame(&mut output, b'F', e.to_string().as_bytes()),
        };
        if let Err(e) = written {
            return IoFailure::new("-", "write", e).report(); // the runner went away, or the disk is full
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
        // a run that fails gives its error line, and no figures are printed
        let (failed, spent) = match &doc {
            Some(d) => {
                let bytes = ob3d::encode(d);
                (bytes.err().map(|e| e.to_string()), start.elapsed().as_secs_f64())
            }
            // the view's figure: its check of the whole file, and a visit of every field (its digest)
            None if op == "view" => {
                let digest = ob3d::view(data).map(|v| v.digest());
                let spent = start.elapsed().as_secs_f64();
                if let Ok(d) = &digest {
                    eprintln!("digest {d:016x}");
                }
                (digest.err().map(|e| e.to_string()), spent)
            }
            None => {
                let decoded = ob3d::decode(data, ob3d::Options::default());
                (decoded.err().map(|e| e.to_string()), start.elapsed().as_secs_f64())
            }
        };
        if let Some(line) = failed {
            eprintln!("{line}");
            return ExitCode::from(EXIT_INVALID);
        }
        if r > 0 {
            times.push(format!("{spent:.9}"));
        }
    }
    say(&format!(
        "{{\"op\": \"{op}\", \"bytes\": {}, \"times\": [{}], \"peak_rss_mib\": {:.2}}}\n",
        data.len(),
        times.join(", "),
        peak_rss_mib()
    ))
}

/// Time streaming decodes that visit every item (op `stream`), or streaming
/// decodes into the streaming encoder writing FILE.copy (op `restream`); the
/// file is read through the stream, never whole, so peak memory is the stream's own.
fn bench_stream(path: &str, op: &str, repeat: usize) -> ExitCode {
    let copy = format!("{path}.copy");
    let mut times = Vec::with_capacity(repeat);
    for r in 0..=repeat {
        let start = std::time::Instant::now();
        if op == "stream" {
            let f = match open_input(path) {
                Ok(f) => f,
                Err(e) => return e.report(),
            };
            let done =
                Stream::new(std::io::BufReader::new(f)).and_then(|mut st| st.try_for_each(|item| item.map(|_| ())));
            if let Err(e) = done {
                eprintln!("{e}");
                return ExitCode::from(EXIT_INVALID);
            }
        } else if restream_command(path, &copy) != ExitCode::SUCCESS {
            return ExitCode::from(EXIT_INVALID);
        }
        let spent = start.elapsed().as_secs_f64();
        if r > 0 {
            times.push(format!("{spent:.9}"));
        }
    }
    say(&format!("{{\"op\": \"{op}\", \"times\": [{}], \"peak_rss_mib\": {:.2}}}\n", times.join(", "), peak_rss_mib()))
}

fn report(result: Result<(), ob3d::Error>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => failed(&e),
    }
}

/// `view FILE`: the view's check and digest against whole decode's: the
/// same error line, or the same digest of every value (exit 3 when not).
fn view_check(data: &[u8]) -> ExitCode {
    let v = match ob3d::view(data) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(EXIT_INVALID);
        }
    };
    let seen = v.digest();
    match ob3d::decode(data, ob3d::Options::default()) {
        Ok(doc) if ob3d::digest_of(&doc) == seen => {
            say(&format!("view ok: {} chunks, digest {seen:016x}\n", v.chunk_count()))
        }
        Ok(doc) => {
            eprintln!("view digest {seen:016x}, decode digest {:016x}", ob3d::digest_of(&doc));
            ExitCode::from(3)
        }
        Err(e) => {
            eprintln!("the view read a file that decode refuses\n{e}");
            ExitCode::from(3)
        }
    }
}

const USAGE: &str = "\
usage: ob3d-rs decode FILE [--lenient]    OB3D-JSON of FILE on stdout; --lenient keeps unreadable chunks raw
       ob3d-rs encode FILE.json -o OUT    the file OB3D-JSON describes, written to OUT
       ob3d-rs validate FILE              the file's meaning-level findings, a line each (exit 1 on an error)
       ob3d-rs view FILE                  check FILE through the zero-copy view: decode's error line, or its
                                          digest of every value, which must be decode's (exit 3 when not)
       ob3d-rs stream FILE                as decode, one record at a time, in bounded memory
       ob3d-rs restream IN OUT            IN through the streaming decoder and encoder into OUT
       ob3d-rs bench FILE decode|encode|view|stream|restream N   time N runs; JSON on stdout
       ob3d-rs serve                      the conformance testee protocol on stdin/stdout
       ob3d-rs --help | --version
FILE, IN and OUT may be - for standard input or output.
Exit status: 0 done, 1 an invalid file or document, 2 a usage or I/O error.
";

fn usage() -> ExitCode {
    eprint!("{USAGE}");
    ExitCode::from(EXIT_USAGE)
}

/// Each command: its operands, and whether it takes `--lenient` or needs `-o OUT`. Options
/// may stand anywhere after the command, `--` ends them, `-` is an operand (standard input
/// or output); anything else that starts with `-` is an unknown option. The same table,
/// rules and lines are ob3d-c's and ob3d-ts's (docs/cli.md).
const COMMANDS: [(&str, usize, &str, bool, bool); 8] = [
    ("decode", 1, "FILE", true, false),
    ("encode", 1, "FILE.json", false, true),
    ("validate", 1, "FILE", false, false),
    ("view", 1, "FILE", false, false),
    ("stream", 1, "FILE", false, false),
    ("restream", 2, "IN OUT", false, false),
    ("bench", 3, "FILE OP N", false, false),
    ("serve", 0, "nothing", false, false),
];

/// A command's arguments, parsed.
struct Args {
    command: &'static str,
    operands: Vec<String>,
    lenient: bool,
    help: bool,
    out: String,
    runs: usize,
}

/// One line saying what was wrong with the arguments; exit 2.
fn bad_args(command: &str, what: &str) -> ExitCode {
    eprintln!("ob3d-rs {command}: {what} (ob3d-rs --help says how)");
    ExitCode::from(EXIT_USAGE)
}

fn parse_args(argv: &[String]) -> Result<Args, ExitCode> {
    let Some(&(command, operands, takes, lenient, out)) = COMMANDS.iter().find(|c| c.0 == argv[1]) else {
        eprintln!("ob3d-rs: no command {} (ob3d-rs --help lists them)", argv[1]);
        return Err(ExitCode::from(EXIT_USAGE));
    };
    let mut a = Args { command, operands: Vec::new(), lenient: false, help: false, out: String::new(), runs: 0 };
    let mut options = true;
    let mut given_out = false;
    let mut rest = argv[2..].iter();
    while let Some(s) = rest.next() {
        if options && s == "--" {
            options = false;
        } else if options && s.starts_with('-') && s != "-" {
            match s.as_str() {
                "--help" | "-h" => a.help = true,
                "--lenient" if lenient => a.lenient = true,
                "-o" if out => {
                    let Some(path) = rest.next() else { return Err(bad_args(command, "-o needs the file to write")) };
                    a.out = path.clone();
                    given_out = true;
                }
                _ => return Err(bad_args(command, &format!("unknown option {s}"))),
            }
        } else if a.operands.len() == operands {
            return Err(bad_args(command, &format!("one argument too many: {s}")));
        } else {
            a.operands.push(s.clone());
        }
    }
    if a.help {
        return Ok(a);
    }
    if a.operands.len() < operands {
        return Err(bad_args(command, &format!("takes {takes}")));
    }
    if out && !given_out {
        return Err(bad_args(command, "needs -o OUT"));
    }
    if command == "bench" {
        let op = a.operands[1].as_str();
        if !["decode", "encode", "view", "stream", "restream"].contains(&op) {
            return Err(bad_args(command, &format!("OP is decode, encode, view, stream or restream, not {op}")));
        }
        let n = &a.operands[2];
        match n.parse::<usize>() {
            Ok(runs) if (1..=1_000_000).contains(&runs) && n.bytes().all(|b| b.is_ascii_digit()) => a.runs = runs,
            _ => return Err(bad_args(command, &format!("N is a whole number of runs from 1 to 1000000, not {n}"))),
        }
    }
    Ok(a)
}

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().collect();
    if argv.len() == 2 && (argv[1] == "--help" || argv[1] == "-h") {
        return say(USAGE);
    }
    if argv.len() == 2 && argv[1] == "--version" {
        return say(&format!(
            "ob3d-rs {} (schema {} {})\nschema digest {}\n",
            ob3d::VERSION,
            ob3d::SCHEMA_NAME,
            ob3d::SCHEMA_VERSION,
            ob3d::SCHEMA_DIGEST
        ));
    }
    if argv.len() < 2 {
        return usage();
    }
    let a = match parse_args(&argv) {
        Ok(a) => a,
        Err(code) => return code,
    };
    if a.help {
        return say(USAGE);
    }
    if a.command == "serve" {
        return serve();
    }
    let path = &a.operands[0];
    match a.command {
        "stream" => {
            let mut out = std::io::stdout().lock();
            return report(if path == "-" {
                stdin_stream().and_then(|st| stream_json(st, &mut out))
            } else {
                match open_input(path) {
                    Ok(f) => Stream::new(std::io::BufReader::new(f)).and_then(|st| stream_json(st, &mut out)),
                    Err(e) => return e.report(),
                }
            });
        }
        "restream" => return restream_command(path, &a.operands[1]),
        "bench" if a.operands[1] == "stream" || a.operands[1] == "restream" => {
            return bench_stream(path, &a.operands[1], a.runs);
        }
        _ => {}
    }
    let data = match read(path) {
        Ok(d) => d,
        Err(e) => return e.report(),
    };
    match a.command {
        "bench" => bench(&data, &a.operands[1], a.runs),
        "decode" => {
            let lenient = a.lenient;
            match ob3d::decode(&data, ob3d::Options { lenient }) {
                Ok(doc) => say(&ob3d::to_json(&doc)),
                Err(e) => {
                    eprintln!("{e}");
                    ExitCode::from(EXIT_INVALID)
                }
            }
        }
        "view" => view_check(&data),
        "validate" => match ob3d::decode(&data, ob3d::Options::default()) {
            Ok(doc) => {
                let findings = ob3d::validate(&doc);
                let text: String = findings.iter().map(|f| format!("{f}\n")).collect();
                if let Err(failure) = write_stdout(&text) {
                    return failure.report(); // a closed pipe ends quietly, whatever was found
                }
                let errors = findings.iter().any(|f| f.severity == "error");
                if errors {
                    ExitCode::from(EXIT_INVALID)
                } else {
                    ExitCode::SUCCESS
                }
            }
            Err(e) => {
                eprintln!("{e}");
                ExitCode::from(EXIT_INVALID)
            }
        },
        "encode" => {
            let bytes = match ob3d::from_json(&data).and_then(|doc| ob3d::encode(&doc)) {
                Ok(b) => b,
                Err(e) => {
                    eprintln!("{e}");
                    return ExitCode::from(EXIT_INVALID);
                }
            };
            let written = if a.out == "-" {
                let mut out = std::io::stdout().lock();
                out.write_all(&bytes).and_then(|()| out.flush()).map_err(|e| IoFailure::new("-", "write", e))
            } else {
                Output::create(&a.out).and_then(|mut out| {
                    let fail = |e: std::io::Error| IoFailure::new(&a.out, "write", e);
                    out.file.as_mut().map_or(Ok(()), |f| f.write_all(&bytes)).map_err(fail)?;
                    out.finish()
                })
            };
            match written {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => e.report(),
            }
        }
        _ => usage(),
    }
}
