// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/container.rs.
//! The IFF container walk: the FORM header, every chunk header and the one
//! settings chunk (R27), the same for the decoder, the view and the stream.
//!
//! Hand-written and format-agnostic: what the schema decides of its
//! container comes in a [`Container`] (`codec.rs` holds the schema's); the
//! messages are the catalog's, as in every codec.

use crate::messages;
use crate::runtime::{Error, Reader};

/// What the schema says of its container.
pub(crate) struct Container {
    pub(crate) form_id: [u8; 4],
    pub(crate) form_type: [u8; 4],
    pub(crate) pref_id: [u8; 4],
    /// The settings chunk's schema path, for the error of a second one.
    pub(crate) pref_path: &'static str,
}

/// One chunk header met by the walk: its offset, its body's offset and its ckSize.
pub(crate) type Head = (usize, usize, usize);

pub(crate) fn be32(buf: &[u8], at: usize) -> u32 {
    let mut a = [0u8; 4];
    if let Some(b) = buf.get(at..at + 4) {
        a.copy_from_slice(b);
    }
    u32::from_be_bytes(a)
}

pub(crate) fn id4(buf: &[u8], at: usize) -> [u8; 4] {
    let mut a = [0u8; 4];
    if let Some(b) = buf.get(at..at + 4) {
        a.copy_from_slice(b);
    }
    a
}

/// An ID for messages: its text when printable, else its hex.
pub(crate) fn describe(id: &[u8]) -> String {
    if id.iter().all(|b| (0x20..=0x7E).contains(b)) {
        id.iter().map(|&b| char::from(b)).collect()
    } else {
        let mut s = String::from("0x");
        for b in id {
            s.push_str(&format!("{b:02x}"));
        }
        s
    }
}

impl Container {
    /// R27's first step: the FORM header of an input of `len` bytes (`head`
    /// holds its first bytes); the FORM's end.
    pub(crate) fn check_form(&self, head: &[u8], len: u64) -> Result<u64, Error> {
        if len < 12 {
            return messages::form_short(0, "/container", len);
        }
        let id = id4(head, 0);
        if id != self.form_id {
            let mut kind = describe(&id);
            // the other IFF-85 groups (and the 64-bit FOR4) name their type too
            if [b"LIST", b"CAT ", b"FOR4"].contains(&&id) {
                kind = format!("{kind} {}", describe(&id4(head, 8)));
            }
            return messages::form_not_iff(0, "/container", &kind);
        }
        let form_size = be32(head, 4);
        if form_size < 4 {
            return messages::form_size_small(4, "/container", u64::from(form_size));
        }
        if id4(head, 8) != self.form_type {
            return messages::form_other_type(8, "/container", &describe(&id4(head, 8)));
        }
        let end = 8 + u64::from(form_size);
        if len < end {
            return messages::form_size_past(4, "/container", u64::from(form_size), end - len);
        }
        if len > end {
            return messages::form_trailing(end as usize, "/container", len - end);
        }
        Ok(end)
    }

    /// Whether the header in `head` is the settings chunk's.
    pub(crate) fn is_pref(&self, head: &[u8]) -> bool {
        head.get(..4) == Some(self.pref_id.as_slice())
    }

    /// The error of a second settings chunk, whose header is at `pos`.
    pub(crate) fn second_pref<T>(&self, pos: usize) -> Result<T, Error> {
        messages::pref_second(pos, self.pref_path)
    }

    /// R27's first two steps over a file in memory: `each` chunk header in
    /// turn; the settings chunk's index and header, if there is one.
    pub(crate) fn walk_each(&self, buf: &[u8], mut each: impl FnMut(Head)) -> Result<Option<(usize, Head)>, Error> {
        let end = self.check_form(buf, buf.len() as u64)? as usize;
        let mut pref: Option<(usize, Head)> = None;
        let mut count = 0;
        let mut pos = 12;
        while pos < end {
            let head = buf.get(pos..end.min(pos + 8)).unwrap_or(&[]);
            let (size, next) = check_head(head, pos as u64, end as u64)?;
            let found = (pos, pos + 8, size as usize);
            if self.is_pref(head) {
                if pref.is_some() {
                    return self.second_pref(pos);
                }
                pref = Some((count, found));
            }
            each(found);
            count += 1;
            pos = next as usize;
        }
        Ok(pref)
    }

    /// Every chunk header of a file in memory, and the settings chunk's index.
    pub(crate) fn walk(&self, buf: &[u8]) -> Result<(Vec<Head>, Option<usize>), Error> {
        let mut heads: Vec<Head> = Vec::new();
        let pref = self.walk_each(buf, |h| heads.push(h))?;
        Ok((heads, pref.map(|(k, _)| k)))
    }

    /// A whole file's chunks, in file order, and what a lenient decode kept
    /// verbatim: the walk (R27), the settings chunk first, then every other
    /// chunk read with its settings, one the schema does not define kept raw
    /// (R3).  Strict, the first problem is the answer; lenient, a chunk whose
    /// content cannot be read is kept raw and named in a warning (R17), while
    /// framing and settings errors stay fatal.
    pub(crate) fn decode_chunks<C, S: Default>(
        &self,
        buf: &[u8],
        lenient: bool,
        d: &FileDecoders<C, S>,
    ) -> Result<(Vec<C>, Vec<String>), Error> {
        let (heads, pref_index) = self.walk(buf)?;

        let mut settings = S::default();
        let mut pref_chunk = None;
        if let Some(k) = pref_index {
            let (_, body, size) = heads.get(k).copied().unwrap_or_default();
            let (decoded, found) = (d.pref)(&mut Reader::new(buf, body, body + size), body)?;
            settings = found;
            pref_chunk = Some(decoded);
        }

        let mut chunks = Vec::new();
        let mut warnings = Vec::new();
        for (k, &(pos, body, size)) in heads.iter().enumerate() {
            if Some(k) == pref_index {
                if let Some(c) = pref_chunk.take() {
                    chunks.push(c);
                }
                continue;
            }
            let id = id4(buf, pos);
            let data = buf.get(body..body + size).unwrap_or(&[]);
            if let Some(decoder) = (d.chunk)(&id) {
                match decoder(&mut Reader::new(buf, body, body + size), &settings) {
                    Ok(chunk) => {
                        chunks.push(chunk);
                        continue;
                    }
                    Err(e) if lenient => warnings.push(format!("chunk {k} ({}) kept verbatim: {e}", describe(&id))),
                    Err(e) => return Err(e),
                }
            }
            chunks.push((d.raw)(id, data.to_vec()));
        }
        Ok((chunks, warnings))
    }
}

/// What a whole-file decode needs of the schema (`codec.rs` holds its):
/// the settings chunk's decoder, given where its body starts (errors count
/// from there), which gives the chunk and its settings; the decoder of each
/// chunk ID the schema defines; and how a chunk is kept raw.
pub(crate) struct FileDecoders<C, S> {
    pub(crate) pref: PrefDecoder<C, S>,
    pub(crate) chunk: fn(&[u8]) -> Option<Decoder<C, S>>,
    pub(crate) raw: fn([u8; 4], Vec<u8>) -> C,
}

/// The settings chunk's decoder: the chunk and the settings it gives.
pub(crate) type PrefDecoder<C, S> = fn(&mut Reader<'_>, usize) -> Result<(C, S), Error>;

/// A chunk's decoder, given the file's settings.
pub(crate) type Decoder<C, S> = fn(&mut Reader<'_>, &S) -> Result<C, Error>;

/// One step of the walk over chunk headers (R4, R27): the header at `pos`
/// (`head` holds up to 8 of its bytes); its size and where the next starts.
pub(crate) fn check_head(head: &[u8], pos: u64, end: u64) -> Result<(u32, u64), Error> {
    if end - pos < 8 {
        return messages::chunk_stray(pos as usize, "/container", end - pos);
    }
    let id = id4(head, 0);
    let size = be32(head, 4);
    let body = pos + 8;
    if u64::from(size) > end - body {
        return messages::chunk_size_past(pos as usize + 4, "/container", &describe(&id), u64::from(size));
    }
    let mut next = body + u64::from(size);
    if size & 1 == 1 {
        if next >= end {
            return messages::chunk_pad_missing(next as usize, "/container", &describe(&id));
        }
        next += 1;
    }
    Ok((size, next))
}
