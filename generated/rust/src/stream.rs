// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/stream.rs.
//! Streaming decode and encode: one chunk or record at a time, in memory
//! independent of the file's size.
//!
//! Hand-written and format-agnostic: it drives the generated per-record
//! decoders and encoders of `codec.rs` through a window over the source
//! that grows only as far as the largest record needs.

use crate::codec::{
    chunk_decoder, counted_info, decode_pref, encode_chunk, encode_record, pref_settings, CountedInfo, Settings,
    CONTAINER,
};
use crate::container::{be32, check_head, id4};
use crate::errors::Category;
use crate::json::{chunk_json, record_json, FORMAT};
use crate::messages;
use crate::model::{Chunk, RawChunk, Record};
use crate::runtime::{Error, Problem, Reader, Spool, Window};
use std::io::{self, Read, Seek, SeekFrom, Write};

/// How far ahead of a record the window is refilled, and its first size.
/// Most records are far smaller; a larger one makes the window grow.
const AHEAD: usize = 16 * 1024;
const WINDOW: usize = 256 * 1024;

/// What a [`Stream`] gives, in file order: each chunk, and after a chunk of
/// records each of its records.
// Unboxed for the reason Record is.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Item {
    /// A chunk.  `chunk` is the whole chunk for chunks without records
    /// (unknown ones too) and None for chunks of records, whose `records`
    /// records follow.
    Chunk {
        /// The chunk's place in the file.
        index: u32,
        /// Its ID.
        id: [u8; 4],
        /// The offset of its header.
        offset: u64,
        /// Its ckSize.
        size: u32,
        /// How many records follow.
        records: u32,
        /// The chunk, when it has no records.
        chunk: Option<Chunk>,
    },
    /// One record of the chunk `chunk_index`.
    Record {
        /// The place of its chunk in the file.
        chunk_index: u32,
        /// Its index in the chunk.
        index: u32,
        /// The offset of its first byte.
        offset: u64,
        /// The record.
        record: Record,
    },
}

struct Open {
    info: CountedInfo,
    count: u32,
    next: u32,
    pos: u64,
    end: u64,
}

/// A streaming decoder over any seekable source (see [`Stream::spooled`] for
/// pipes).  Checks and errors are those of strict [`crate::decode`], met in
/// the same order (R27): the FORM header, the walk over every chunk header
/// and PREF when the stream is made, then each chunk as it comes.  After an
/// error the iterator ends.
pub struct Stream<R> {
    src: R,
    win: Window,
    settings: Settings,
    pref: Option<(u32, Chunk)>,
    end: u64,
    next_head: u64,
    chunk_index: u32,
    open: Option<Open>,
    done: bool,
    window: usize,
}

/// The source failed or ended early (R32); the system's error, when there is one, is its source.
fn io_fail<T>(at: u64, e: std::io::Error) -> Result<T, Error> {
    messages::source_failed(at as usize, "/container").map_err(|err| Error { io: Some(std::sync::Arc::new(e)), ..err })
}

/// Errors inside the window count from its start: make them file offsets.
fn rebase(mut e: Error, base: u64) -> Error {
    if let Some(offset) = e.offset.as_mut() {
        *offset += base;
    }
    e
}

impl Stream<Spool> {
    /// A stream over input that cannot seek: it is first copied to a temporary file.
    pub fn spooled<I: Read>(mut input: I) -> Result<Stream<Spool>, Error> {
        match Spool::new(&mut input) {
            Ok(spool) => Stream::new(spool),
            Err(_) => messages::spool_unseekable(0, "/container"),
        }
    }
}

impl<R: Read + Seek> Stream<R> {
    /// Open a stream: reads the FORM header, walks every chunk header and decodes PREF (R27).
    pub fn new(src: R) -> Result<Stream<R>, Error> {
        Stream::with_window(src, WINDOW)
    }

    /// The same with a first window of `window` bytes instead of 256 KiB (at
    /// least 16): smaller for tight memory, tiny to make every record meet
    /// the window's end (the fuzz target does).
    pub fn with_window(mut src: R, window: usize) -> Result<Stream<R>, Error> {
        let window = window.max(16);
        let len = src.seek(SeekFrom::End(0)).or_else(|e| io_fail(0, e))?;
        let mut head = [0u8; 12];
        let got = (len as usize).min(12);
        if let Some(dst) = head.get_mut(..got) {
            src.seek(SeekFrom::Start(0)).and_then(|_| src.read_exact(dst)).or_else(|e| io_fail(0, e))?;
        }
        let end = CONTAINER.check_form(&head, len)?;
        // The walk keeps only where PREF is, so its memory does not grow with the file.
        let mut pref_at: Option<(u32, u64, u32)> = None;
        let mut pos = 12;
        let mut index = 0u32;
        while pos < end {
            let want = (end - pos).min(8) as usize;
            let mut head = [0u8; 8];
            if let Some(dst) = head.get_mut(..want) {
                src.seek(SeekFrom::Start(pos)).and_then(|_| src.read_exact(dst)).or_else(|e| io_fail(pos, e))?;
            }
            let (size, next) = check_head(head.get(..want).unwrap_or(&[]), pos, end)?;
            if CONTAINER.is_pref(&head) {
                if pref_at.is_some() {
                    return CONTAINER.second_pref(pos as usize);
                }
                pref_at = Some((index, pos, size));
            }
            index += 1;
            pos = next;
        }
        let mut win = Window::new();
        let mut settings = Settings::default();
        let mut pref = None;
        if let Some((k, at, size)) = pref_at {
            win.load(&mut src, at + 8, size as usize)?;
            let mut r = Reader::new(&win.buf, 0, size as usize);
            let (chunk, found) = decode_pref(&mut r, 0).map_err(|e| rebase(e, at + 8))?;
            settings = found;
            pref = Some((k, chunk));
        }
        Ok(Stream { src, win, settings, pref, end, next_head: 12, chunk_index: 0, open: None, done: false, window })
    }

    /// The settings of the file's PREF chunk, defaults without one.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The FORM's ckSize.
    pub fn form_size(&self) -> u32 {
        (self.end - 8) as u32
    }

    fn next_record(&mut self) -> Result<Item, Error> {
        let Some(open) = self.open.as_mut() else {
            return messages::source_failed(self.next_head as usize, "/container");
        };
        let left = (open.end - open.pos) as usize;
        let want = left.min(self.window);
        if self.win.held(open.pos) < want.min(AHEAD.min(self.window / 4)) {
            self.win.load(&mut self.src, open.pos, want)?;
        }
        loop {
            let base = self.win.base;
            let start = (open.pos - base) as usize;
            let mut r = Reader::window(&self.win.buf, start, self.win.buf.len(), (open.end - base) as usize);
            match (open.info.decode)(&mut r, &self.settings, open.next) {
                Ok(record) => {
                    let item =
                        Item::Record { chunk_index: self.chunk_index - 1, index: open.next, offset: open.pos, record };
                    open.pos = base + r.pos as u64;
                    open.next += 1;
                    return Ok(item);
                }
                Err(e) if !r.starved => return Err(rebase(e, base)),
                Err(_) => {
                    // The record runs past the window: hold more of it and decode it again.
                    let held = self.win.held(open.pos);
                    let more = held.saturating_mul(2).max(self.window).min(left);
                    self.win.load(&mut self.src, open.pos, more)?;
                }
            }
        }
    }

    fn step(&mut self) -> Result<Option<Item>, Error> {
        if let Some(open) = &self.open {
            if open.next < open.count {
                return self.next_record().map(Some);
            }
            if open.pos != open.end {
                return messages::records_leftover(open.pos as usize, open.info.path, open.end - open.pos);
            }
            self.open = None;
        }
        if self.next_head >= self.end {
            return Ok(None);
        }
        // The walk has checked every header already.
        let at = self.next_head;
        let mut head = [0u8; 8];
        self.src.seek(SeekFrom::Start(at)).and_then(|_| self.src.read_exact(&mut head)).or_else(|e| io_fail(at, e))?;
        let id = id4(&head, 0);
        let size = be32(&head, 4);
        let body = at + 8;
        let index = self.chunk_index;
        self.chunk_index += 1;
        self.next_head = body + u64::from(size) + u64::from(size & 1);
        let item = |records: u32, chunk: Option<Chunk>| Item::Chunk { index, id, offset: at, size, records, chunk };
        if let Some((k, pref)) = &self.pref {
            if *k == index {
                return Ok(Some(item(0, Some(pref.clone()))));
            }
        }
        if let Some(info) = counted_info(&id) {
            let want = (size as usize).min(self.window);
            self.win.load(&mut self.src, body, want)?;
            let end = body + u64::from(size);
            let mut r = Reader::window(&self.win.buf, 0, self.win.buf.len(), size as usize);
            let count = r
                .count(info.count_size, info.count_path)
                .and_then(|n| r.check_count(u64::from(n), info.min_size, info.path, info.count_name).map(|()| n))
                .map_err(|e| rebase(e, body))?;
            let pos = body + info.count_size as u64;
            self.open = Some(Open { info, count, next: 0, pos, end });
            return Ok(Some(item(count, None)));
        }
        // A chunk without records comes whole.
        self.win.load(&mut self.src, body, size as usize)?;
        let data = self.win.buf.get(..size as usize).unwrap_or(&[]);
        let chunk = match chunk_decoder(&id) {
            Some(decoder) => {
                decoder(&mut Reader::new(data, 0, data.len()), &self.settings).map_err(|e| rebase(e, body))?
            }
            None => Chunk::Raw(RawChunk { id, data: data.to_vec() }),
        };
        Ok(Some(item(0, Some(chunk))))
    }
}

impl<R: Read + Seek> Iterator for Stream<R> {
    type Item = Result<Item, Error>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        match self.step() {
            Ok(Some(item)) => Some(Ok(item)),
            Ok(None) => {
                self.done = true;
                None
            }
            Err(e) => {
                self.done = true;
                Some(Err(e))
            }
        }
    }
}

/// Assembles the canonical OB3D-JSON text of a file from its stream's items:
/// the same text as [`crate::to_json`] of the whole document, in pieces.
#[derive(Debug, Default)]
pub struct JsonAssembler {
    chunks: u32,
    records: u32,
    open_records: bool,
    started: bool,
}

impl JsonAssembler {
    /// A new assembler; nothing is written yet.
    pub fn new() -> Self {
        JsonAssembler::default()
    }

    fn start(&mut self, o: &mut String) {
        if !self.started {
            o.push_str("{\"format\":\"");
            o.push_str(FORMAT);
            o.push_str("\",\"chunks\":[");
            self.started = true;
        }
    }

    fn close_records(&mut self, o: &mut String) {
        if self.open_records {
            o.push_str(if self.records > 0 { "\n]}" } else { "]}" });
            self.open_records = false;
        }
    }

    /// Append the text of one item.
    pub fn item(&mut self, o: &mut String, item: &Item) {
        self.start(o);
        match item {
            Item::Chunk { id, chunk, .. } => {
                self.close_records(o);
                o.push_str(if self.chunks > 0 { ",\n" } else { "\n" });
                self.chunks += 1;
                self.records = 0;
                match chunk {
                    Some(c) => chunk_json(o, c),
                    None => {
                        o.push_str("{\"id\":");
                        crate::runtime::json_string(o, id);
                        o.push_str(",\"records\":[");
                        self.open_records = true;
                    }
                }
            }
            Item::Record { record, .. } => {
                o.push_str(if self.records > 0 { ",\n" } else { "\n" });
                self.records += 1;
                record_json(o, record);
            }
        }
    }

    /// Append the end of the text.
    pub fn finish(&mut self, o: &mut String) {
        self.start(o);
        self.close_records(o);
        o.push_str(if self.chunks > 0 { "\n]}\n" } else { "]}\n" });
    }
}

fn model_error(location: &str, message: String) -> Error {
    Problem::new("", message).within(location).into_error()
}

/// A sink the system would not write to.
fn io_error(message: String, e: std::io::Error) -> Error {
    Error { category: Category::IoError, io: Some(std::sync::Arc::new(e)), ..model_error("/", message) }
}

/// The bytes one record takes, for declaring sizes to a [`Writer`] whose sink cannot seek.
pub fn record_size(record: &Record, settings: &Settings) -> Result<u64, Error> {
    let mut out = Vec::new();
    encode_record(&mut out, record, settings).map_err(Problem::into_error)?;
    Ok(out.len() as u64)
}

/// A whole chunk's ckSize.  A chunk of records' ckSize is 4 plus its
/// records' sizes; the FORM's is 4 plus, for each chunk, 8 and its ckSize
/// rounded up to even.
pub fn chunk_size(chunk: &Chunk, settings: &Settings) -> Result<u64, Error> {
    let mut out = Vec::new();
    encode_chunk(&mut out, chunk, settings).map_err(Problem::into_error)?;
    Ok(out.len() as u64)
}

type Patch<W> = fn(&mut W, u64, &[u8]) -> io::Result<()>;

fn patch_at<W: Write + Seek>(w: &mut W, at: u64, bytes: &[u8]) -> io::Result<()> {
    let back = w.stream_position()?;
    w.seek(SeekFrom::Start(at))?;
    w.write_all(bytes)?;
    w.seek(SeekFrom::Start(back))?;
    Ok(())
}

struct OpenChunk {
    id: [u8; 4],
    at: u64,
    count: Option<u32>,
    size: Option<u32>,
    records: u32,
    count_size: usize,
}

/// The largest count a count field of `size` bytes holds.
fn count_max(size: usize) -> u32 {
    if size >= 4 {
        u32::MAX
    } else {
        (1u32 << (8 * size)) - 1
    }
}

/// Bytes gathered before they go to the sink.
const FLUSH_AT: usize = 64 * 1024;

/// Writes a FORM OB3D file chunk by chunk and record by record, in memory
/// independent of its size.
///
/// [`Writer::new`] takes a seekable sink and patches sizes and counts left
/// as None; [`Writer::declared`] takes any sink and needs every size
/// declared ([`record_size`] and [`chunk_size`] compute them).  Declared
/// values are checked against what was written.  `settings` size the
/// floats (R4); without them they come from a PREF chunk written first, and
/// a PREF written later must agree with those the chunks before it used.
pub struct Writer<W: Write> {
    sink: W,
    patch: Option<Patch<W>>,
    origin: u64,
    buf: Vec<u8>,
    flushed: u64,
    form_size: Option<u32>,
    settings: Settings,
    chunks: u32,
    seen_pref: bool,
    open: Option<OpenChunk>,
}

impl<W: Write + Seek> Writer<W> {
    /// A writer on a seekable sink: sizes and counts may be left to patch.
    pub fn new(mut sink: W, settings: Option<Settings>) -> Result<Writer<W>, Error> {
        let origin = sink.stream_position().map_err(|e| io_error("the sink cannot tell its position".into(), e))?;
        let mut w = Writer::make(sink, None, settings);
        w.patch = Some(patch_at::<W>);
        w.origin = origin;
        Ok(w)
    }
}

impl<W: Write> Writer<W> {
    /// A writer on any sink, with the FORM's ckSize declared beforehand.
    pub fn declared(sink: W, form_size: u32, settings: Option<Settings>) -> Result<Writer<W>, Error> {
        if form_size < 4 {
            return Err(model_error("/", messages::writer_form_size_text()));
        }
        Ok(Writer::make(sink, Some(form_size), settings))
    }

    fn make(sink: W, form_size: Option<u32>, settings: Option<Settings>) -> Writer<W> {
        let mut buf = Vec::with_capacity(FLUSH_AT + 1024);
        buf.extend_from_slice(&CONTAINER.form_id);
        buf.extend_from_slice(&form_size.unwrap_or(0).to_be_bytes());
        buf.extend_from_slice(&CONTAINER.form_type);
        Writer {
            sink,
            patch: None,
            origin: 0,
            buf,
            flushed: 0,
            form_size,
            settings: settings.unwrap_or_default(),
            chunks: 0,
            seen_pref: false,
            open: None,
        }
    }

    /// The settings floats are written with.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    fn here(&self) -> String {
        format!("/chunks/{}", self.chunks)
    }

    fn pos(&self) -> u64 {
        self.flushed + self.buf.len() as u64
    }

    fn flush(&mut self, threshold: usize) -> Result<(), Error> {
        if self.buf.len() < threshold || self.buf.is_empty() {
            return Ok(());
        }
        self.sink.write_all(&self.buf).map_err(|e| io_error(format!("the sink failed while writing: {e}"), e))?;
        self.flushed += self.buf.len() as u64;
        self.buf.clear();
        Ok(())
    }

    fn put_u32(&mut self, at: u64, v: u32) -> Result<(), Error> {
        self.put_be(at, &v.to_be_bytes())
    }

    /// Patch bytes already written (a size, or a count of its schema width).
    fn put_be(&mut self, at: u64, bytes: &[u8]) -> Result<(), Error> {
        if at >= self.flushed {
            let from = (at - self.flushed) as usize;
            if let Some(dst) = self.buf.get_mut(from..from + bytes.len()) {
                dst.copy_from_slice(bytes);
            }
            return Ok(());
        }
        match self.patch {
            Some(patch) => patch(&mut self.sink, self.origin + at, bytes)
                .map_err(|e| io_error(format!("the sink failed while patching a size: {e}"), e)),
            None => Err(model_error("/", "the sink cannot seek".into())),
        }
    }

    fn closed_chunk(&self) -> Result<(), Error> {
        if self.open.is_some() {
            return Err(model_error(&self.here(), messages::writer_chunk_open_text()));
        }
        Ok(())
    }

    /// A whole chunk of any kind.
    pub fn chunk(&mut self, chunk: &Chunk) -> Result<(), Error> {
        self.closed_chunk()?;
        let here = self.here();
        if let Some(found) = pref_settings(chunk) {
            if self.seen_pref {
                return Err(model_error(&here, messages::pref_second_text()));
            }
            let mine = found.map_err(|p| p.within(&here).into_error())?;
            if self.chunks > 0 && mine != self.settings {
                let msg = messages::writer_pref_differs_text("Writer");
                return Err(model_error(&here, msg));
            }
            self.settings = mine;
            self.seen_pref = true;
        }
        let start = self.buf.len();
        self.buf.extend_from_slice(&[0u8; 8]);
        let id = match encode_chunk(&mut self.buf, chunk, &self.settings) {
            Ok(id) => id,
            Err(p) => {
                self.buf.truncate(start);
                return Err(p.within(&here).into_error());
            }
        };
        let Ok(size) = u32::try_from(self.buf.len() - start - 8) else {
            self.buf.truncate(start);
            return Err(model_error(&here, messages::chunk_too_big_text()));
        };
        if let Some(head) = self.buf.get_mut(start..start + 8) {
            head[..4].copy_from_slice(&id);
            head[4..].copy_from_slice(&size.to_be_bytes());
        }
        if size & 1 == 1 {
            self.buf.push(0);
        }
        self.chunks += 1;
        self.flush(FLUSH_AT)
    }

    /// Open a chunk of records: its count and ckSize, or None to patch them.
    pub fn begin(&mut self, id: [u8; 4], count: Option<u32>, size: Option<u32>) -> Result<(), Error> {
        self.closed_chunk()?;
        let here = self.here();
        let Some(info) = counted_info(&id) else {
            return Err(model_error(&here, messages::not_records_text()));
        };
        if (count.is_none() || size.is_none()) && self.patch.is_none() {
            return Err(model_error(&here, messages::writer_unseekable_chunk_text()));
        }
        let max = count_max(info.count_size);
        if count.is_some_and(|n| n > max) {
            return Err(model_error(&here, messages::writer_count_beyond_text(u64::from(max))));
        }
        self.open = Some(OpenChunk { id, at: self.pos(), count, size, records: 0, count_size: info.count_size });
        self.buf.extend_from_slice(&id);
        self.buf.extend_from_slice(&size.unwrap_or(0).to_be_bytes());
        let zero = [0u8; 4];
        let bytes = count.map_or(zero, u32::to_be_bytes);
        self.buf.extend_from_slice(bytes.get(4 - info.count_size..).unwrap_or(&bytes));
        self.flush(FLUSH_AT)
    }

    /// One record of the open chunk.
    pub fn record(&mut self, record: &Record) -> Result<(), Error> {
        let here = self.here();
        let Some(open) = self.open.as_mut() else {
            return Err(model_error(&here, messages::writer_no_chunk_text()));
        };
        if record.chunk_id() != open.id {
            return Err(model_error(&format!("{here}/records/{}", open.records), "a record of another chunk".into()));
        }
        if let Some(n) = open.count.filter(|&n| open.records >= n) {
            return Err(model_error(&here, messages::writer_more_records_text(u64::from(n))));
        }
        let max = count_max(open.count_size);
        if open.records == max {
            return Err(model_error(&here, messages::writer_records_max_text(u64::from(max))));
        }
        let start = self.buf.len();
        if let Err(p) = encode_record(&mut self.buf, record, &self.settings) {
            self.buf.truncate(start);
            return Err(p.within(&format!("{here}/records/{}", open.records)).into_error());
        }
        open.records += 1;
        self.flush(FLUSH_AT)
    }

    /// Close the chunk of records: declared values are checked, unknown ones patched.
    pub fn end(&mut self) -> Result<(), Error> {
        let here = self.here();
        let Some(open) = self.open.take() else {
            return Err(model_error(&here, messages::writer_no_chunk_text()));
        };
        let Ok(size) = u32::try_from(self.pos() - open.at - 8) else {
            return Err(model_error(&here, messages::chunk_too_big_text()));
        };
        if let Some(declared) = open.size.filter(|&d| d != size) {
            return Err(model_error(&here, messages::writer_bytes_written_text(u64::from(size), u64::from(declared))));
        }
        if let Some(declared) = open.count.filter(|&d| d != open.records) {
            return Err(model_error(
                &here,
                messages::writer_records_written_text(u64::from(open.records), u64::from(declared)),
            ));
        }
        if open.size.is_none() {
            self.put_u32(open.at + 4, size)?;
        }
        if open.count.is_none() {
            let bytes = open.records.to_be_bytes();
            self.put_be(open.at + 8, bytes.get(4 - open.count_size..).unwrap_or(&bytes))?;
        }
        if size & 1 == 1 {
            self.buf.push(0);
        }
        self.chunks += 1;
        self.flush(FLUSH_AT)
    }

    /// Finish the FORM, give the last bytes to the sink, and return it.
    pub fn finish(mut self) -> Result<W, Error> {
        self.closed_chunk()?;
        let Ok(size) = u32::try_from(self.pos() - 8) else {
            return Err(model_error("/chunks", messages::form_too_big_text()));
        };
        if let Some(declared) = self.form_size.filter(|&d| d != size) {
            return Err(model_error(
                "/chunks",
                messages::writer_form_written_text(u64::from(size), u64::from(declared)),
            ));
        }
        if self.form_size.is_none() {
            self.put_u32(4, size)?;
        }
        self.flush(0)?;
        self.sink.flush().map_err(|e| io_error(format!("the sink failed while writing: {e}"), e))?;
        Ok(self.sink)
    }
}
