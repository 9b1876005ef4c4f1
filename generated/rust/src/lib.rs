// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
#![doc = include_str!("../README.md")]
//!
//! [`decode`] reads a FORM OB3D file into a [`Document`]; [`encode`] writes it
//! back byte for byte (R24); [`to_json`] and [`from_json`] convert to and from
//! the canonical OB3D-JSON text.  [`Stream`] decodes one record at a time and
//! [`Writer`] encodes one record at a time, in memory independent of the
//! file's size.  Counts and lengths are not stored (R13):
//! the encoder writes them from the data.  Float fields hold [`Float`] values
//! of the variant the document's PREF chunk selects for their kind (R4, R6).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

// The validation runtime is the same for every schema; one without keyframes
// or point rules leaves some of it unused.
#[allow(dead_code)]
mod check;
mod codec;
pub mod consts;
mod container;
mod errors;
mod json;
mod messages;
mod model;
// The runtime is the same for every schema; a schema without, say, ULONG
// arrays leaves some of its readers unused.
#[allow(dead_code)]
mod runtime;
mod stream;
mod validate;
mod view;

pub use check::Finding;
pub use codec::{decode, encode, settings_of, write_to, Options, Settings};
pub use errors::Category;
pub use json::{chunk_json, from_json, record_json, to_json, FORMAT};
pub use model::*;
pub use runtime::{
    extended_to_f64, BeInt, Encoding, Error, Float, FloatRef, Floats, FloatsIter, Ints, Latin1, SmallArray, SmallList,
    Spool,
};
pub use stream::{chunk_size, record_size, Item, JsonAssembler, Stream, Writer};
pub use validate::validate;
pub use view::*;

/// This crate's version: the schema's and a release number.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// The schema this crate was generated from.
pub const SCHEMA_NAME: &str = "OB3D";
/// The schema version: spec revision and errata level.
pub const SCHEMA_VERSION: &str = "1.41";
/// The digest of the schema text this crate was generated from (`ob3d-rs --version`).
pub const SCHEMA_DIGEST: &str = "fc8bdc586ed4ce41";
/// The revision of the source specification.
pub const SPEC_REVISION: u32 = 1;
/// How many errata the schema applies.
pub const ERRATA_LEVEL: u32 = 41;
