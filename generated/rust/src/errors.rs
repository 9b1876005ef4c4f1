// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! The error categories of the schema (R25), shared by every codec.

use std::fmt;

/// An error category; [`Category::name`] is its schema name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Category {
    /// The input ends inside a header or a fixed-size field: fewer than 12 bytes, fewer
    /// bytes than the FORM ckSize claims, or a fixed-size field running past its chunk's
    /// end.
    Truncated,
    /// A FORM ckSize below 4, bytes after the FORM, a chunk ckSize running past the
    /// FORM's end, an odd chunk's pad byte missing at the FORM's end, or 1 to 7 stray
    /// bytes that cannot hold a chunk header.
    BadSize,
    /// The input does not start with FORM, or its form type is not OB3D.
    BadForm,
    /// A second PREF chunk, or a float-kind value outside that kind's list (R4, R6).
    BadPref,
    /// A tag value the schema does not define (R17).
    UnknownTag,
    /// preflines or maclines differ from the text's lines, or the text does not end in a
    /// newline (R12); or a context size that cannot be known (PRIM_NURBWeights with no
    /// PRIM_Points before it, SPLN_NURBWeights outside SPLN).
    CountMismatch,
    /// Bytes remain after a chunk's last record (R13).
    LeftoverBytes,
    /// A count or length read from the file needs more bytes than remain in its chunk;
    /// checked before anything is allocated.
    TooLarge,
    /// A model the encoder cannot write faithfully: an array whose length disagrees with
    /// its context size, a value out of its type's range, a float value of a variant
    /// other than the PREF's, a second PREF.
    BadModel,
    /// The operating system could not read the input or write the output (a missing file,
    /// a directory, a failing disk); the message ends with the system's own words. Says
    /// nothing about the file's format.
    IoError,
}

impl Category {
    /// The category's schema name (`"truncated"`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Category::Truncated => "truncated",
            Category::BadSize => "bad-size",
            Category::BadForm => "bad-form",
            Category::BadPref => "bad-pref",
            Category::UnknownTag => "unknown-tag",
            Category::CountMismatch => "count-mismatch",
            Category::LeftoverBytes => "leftover-bytes",
            Category::TooLarge => "too-large",
            Category::BadModel => "bad-model",
            Category::IoError => "io-error",
        }
    }
}

impl fmt::Display for Category {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
