// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/runtime.rs.
//! Target-generic runtime of the generated Rust OB3D codec.
//!
//! Hand-written and format-agnostic: the error type, float variants that
//! keep every bit, ISO-8859-1 text, the bounded big-endian reader, writers,
//! PREF line lookup (R12, R31) and OB3D-JSON lexis with a small JSON reader.
//! Everything that names a chunk or a tag is generated from the schema.
//! Every read of input goes through `get`, so no input can panic it.

use crate::errors::Category;
use crate::messages;
use std::fmt;
use std::fs::{File, OpenOptions};
use std::io::{self, Read, Seek, SeekFrom};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

// ------------------------------------------------------------------ errors

/// A decode or encode error: its schema category, where it was met, and why.
///
/// Its text is the one line every codec writes:
///
/// ```
/// let err = ob3d::decode(b"FORM\0\0\0\x04ILBM", ob3d::Options::default()).unwrap_err();
/// assert_eq!((err.category, err.offset), (ob3d::Category::BadForm, Some(8)));
/// assert!(err.to_string().starts_with("bad-form at offset 8: "));
/// ```
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Error {
    /// The error category of the schema (R25).
    pub category: Category,
    /// Decode errors: the byte offset in the input.
    pub offset: Option<u64>,
    /// Encode errors: the model or OB3D-JSON path (`/chunks/0/records/3/tags/1/diffuse`).
    pub location: String,
    /// The schema path of what was being read.
    pub path: String,
    /// What went wrong.
    pub message: String,
    /// For an io-error, what the system said; [`std::error::Error::source`] gives it.
    pub io: Option<Arc<io::Error>>,
}

impl PartialEq for Error {
    /// Errors are equal when their lines are: an io-error's source is not compared.
    fn eq(&self, other: &Error) -> bool {
        (self.category, self.offset, &self.location, &self.path, &self.message)
            == (other.category, other.offset, &other.location, &other.path, &other.message)
    }
}

impl Eq for Error {}

impl Error {
    /// An io-error at `location` (a path, or `-`): `cannot {what}: ` and the
    /// system's own words, as every codec's command line reports it (R32).
    pub fn io(location: &str, what: &str, e: io::Error) -> Error {
        let text = e.to_string();
        // the words alone, as C's strerror gives them, without Rust's "(os error N)"
        let words = text.rfind(" (os error ").map_or(text.as_str(), |i| &text[..i]).to_string();
        Error {
            category: Category::IoError,
            offset: None,
            location: location.to_string(),
            path: String::new(),
            message: format!("cannot {what}: {words}"),
            io: Some(Arc::new(e)),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.offset {
            Some(offset) => write!(f, "{} at offset {}: {}", self.category, offset, self.message)?,
            None => {
                let at = if self.location.is_empty() { "/" } else { &self.location };
                write!(f, "{} at {}: {}", self.category, at, self.message)?
            }
        }
        if !self.path.is_empty() {
            write!(f, " ({})", self.path)?;
        }
        Ok(())
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        self.io.as_deref().map(|e| e as &(dyn std::error::Error + 'static))
    }
}

#[cold]
pub(crate) fn fail<T>(category: Category, offset: usize, path: &str, message: String) -> Result<T, Error> {
    Err(Error {
        category,
        offset: Some(offset as u64),
        location: String::new(),
        path: path.to_string(),
        message,
        io: None,
    })
}

/// A model problem met while encoding or reading OB3D-JSON; callers prefix
/// its location with the steps that enclose it.
#[derive(Debug)]
pub(crate) struct Problem {
    pub message: String,
    pub location: String,
}

impl Problem {
    pub(crate) fn new(field: &str, message: String) -> Self {
        let location = if field.is_empty() { String::new() } else { format!("/{field}") };
        Problem { message, location }
    }

    pub(crate) fn within(mut self, segment: &str) -> Self {
        self.location.insert_str(0, segment);
        self
    }

    pub(crate) fn into_error(self) -> Error {
        Error {
            category: Category::BadModel,
            offset: None,
            location: self.location,
            path: String::new(),
            message: self.message,
            io: None,
        }
    }
}

// ------------------------------------------------------------------ text

/// ISO-8859-1 bytes (R9): one byte per character, kept exactly.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Default)]
pub struct Latin1(pub Vec<u8>);

impl Latin1 {
    /// The text of a string of ISO-8859-1 characters, or None when one is above U+00FF.
    pub fn from_text(text: &str) -> Option<Latin1> {
        text.chars().map(|c| u8::try_from(u32::from(c)).ok()).collect::<Option<Vec<u8>>>().map(Latin1)
    }

    /// The bytes as written in the file.
    pub fn as_bytes(&self) -> &[u8] {
        &self.0
    }
}

impl fmt::Display for Latin1 {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for &b in &self.0 {
            write!(f, "{}", char::from(b))?;
        }
        Ok(())
    }
}

// ------------------------------------------------------------------ small lists

/// A list that holds its first item in place, as a tag list does: most
/// records of a mesh have one tag, and a `Vec` would cost an allocation (and
/// 32 bytes of heap) for each. It reads as a slice (`len`, `iter`, indexing,
/// `first`) and is built like a `Vec`.
///
/// ```
/// use ob3d::SmallList;
/// let mut list: SmallList<u32> = SmallList::new();
/// list.push(7);
/// list.push(8);
/// assert_eq!(list, SmallList::from(vec![7, 8]));
/// assert_eq!((list.len(), list[1]), (2, 8));
/// ```
#[derive(Clone)]
pub struct SmallList<T>(ListRepr<T>);

#[derive(Clone)]
enum ListRepr<T> {
    One(T),
    // Also the empty list, which allocates nothing.
    Many(Vec<T>),
}

impl<T> SmallList<T> {
    /// An empty list; it allocates nothing.
    pub const fn new() -> Self {
        SmallList(ListRepr::Many(Vec::new()))
    }

    /// An empty list with room for `n` items: a list of one allocates nothing.
    #[inline]
    pub fn with_capacity(n: usize) -> Self {
        SmallList(ListRepr::Many(if n <= 1 { Vec::new() } else { Vec::with_capacity(n) }))
    }

    /// Add an item at the end.
    // Always: left to itself rustc kept it out of line in the tag-list decoder,
    // 5% of a mesh's decode.
    #[inline(always)]
    pub fn push(&mut self, item: T) {
        match &mut self.0 {
            ListRepr::Many(v) if v.capacity() == 0 => self.0 = ListRepr::One(item),
            ListRepr::Many(v) => v.push(item),
            ListRepr::One(_) => {
                let mut v = self.take_vec();
                v.push(item);
                self.0 = ListRepr::Many(v);
            }
        }
    }

    /// Insert an item at `index`, as [`Vec::insert`] does.
    pub fn insert(&mut self, index: usize, item: T) {
        self.edit(|v| v.insert(index, item));
    }

    /// Remove and return the item at `index`, as [`Vec::remove`] does.
    pub fn remove(&mut self, index: usize) -> T {
        self.edit(|v| v.remove(index))
    }

    /// Remove and return the last item.
    pub fn pop(&mut self) -> Option<T> {
        self.edit(Vec::pop)
    }

    /// Remove every item.
    pub fn clear(&mut self) {
        self.0 = ListRepr::Many(Vec::new());
    }

    /// Keep the first `len` items, as [`Vec::truncate`] does.
    pub fn truncate(&mut self, len: usize) {
        if len < self.len() {
            self.edit(|v| v.truncate(len));
        }
    }

    /// Keep the items `keep` is true of, in order, as [`Vec::retain`] does.
    pub fn retain(&mut self, keep: impl FnMut(&T) -> bool) {
        self.edit(|v| v.retain(keep));
    }

    /// The items as a slice.
    #[inline]
    pub fn as_slice(&self) -> &[T] {
        match &self.0 {
            ListRepr::One(item) => std::slice::from_ref(item),
            ListRepr::Many(v) => v,
        }
    }

    /// The items as a mutable slice.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        match &mut self.0 {
            ListRepr::One(item) => std::slice::from_mut(item),
            ListRepr::Many(v) => v,
        }
    }

    /// The items as a `Vec`.
    pub fn into_vec(self) -> Vec<T> {
        match self.0 {
            ListRepr::One(item) => vec![item],
            ListRepr::Many(v) => v,
        }
    }

    fn take_vec(&mut self) -> Vec<T> {
        std::mem::take(self).into_vec()
    }

    /// `change` made to the items as a `Vec`, then held as a list again (a
    /// single item back in place): the rarer edits need no code of their own.
    fn edit<R>(&mut self, change: impl FnOnce(&mut Vec<T>) -> R) -> R {
        let mut v = self.take_vec();
        let out = change(&mut v);
        *self = SmallList::from(v);
        out
    }
}

impl<T> Default for SmallList<T> {
    fn default() -> Self {
        SmallList::new()
    }
}

impl<T> std::ops::Deref for SmallList<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T> std::ops::DerefMut for SmallList<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        self.as_mut_slice()
    }
}

impl<T> From<Vec<T>> for SmallList<T> {
    fn from(mut v: Vec<T>) -> Self {
        match v.len() {
            0 => SmallList::new(),
            1 => SmallList(ListRepr::One(v.remove(0))),
            _ => SmallList(ListRepr::Many(v)),
        }
    }
}

impl<T, const N: usize> From<[T; N]> for SmallList<T> {
    fn from(items: [T; N]) -> Self {
        SmallList::from(Vec::from(items))
    }
}

impl<T> FromIterator<T> for SmallList<T> {
    fn from_iter<I: IntoIterator<Item = T>>(iter: I) -> Self {
        SmallList::from(iter.into_iter().collect::<Vec<T>>())
    }
}

impl<T> Extend<T> for SmallList<T> {
    fn extend<I: IntoIterator<Item = T>>(&mut self, iter: I) {
        for item in iter {
            self.push(item);
        }
    }
}

impl<T> IntoIterator for SmallList<T> {
    type Item = T;
    type IntoIter = std::vec::IntoIter<T>;
    fn into_iter(self) -> Self::IntoIter {
        self.into_vec().into_iter()
    }
}

impl<'a, T> IntoIterator for &'a SmallList<T> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl<'a, T> IntoIterator for &'a mut SmallList<T> {
    type Item = &'a mut T;
    type IntoIter = std::slice::IterMut<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_mut_slice().iter_mut()
    }
}

// Equal when the items are: how a list holds them is not part of its value.
impl<T: PartialEq> PartialEq for SmallList<T> {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: Eq> Eq for SmallList<T> {}

impl<T: std::hash::Hash> std::hash::Hash for SmallList<T> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.as_slice().hash(state);
    }
}

impl<T: fmt::Debug> fmt::Debug for SmallList<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.as_slice()).finish()
    }
}

/// An array of up to `N` integers held in place, more on the heap: the point
/// indices of a triangle or a quad cost no allocation. It reads as a slice and
/// is built like a `Vec`; `N` is chosen so that it takes 48 bytes (as
/// `[Float; 3]` does), so it can sit inside a tag without a `Box`.
///
/// ```
/// use ob3d::SmallArray;
/// let points: SmallArray<u32, 11> = SmallArray::from(vec![0, 1, 2]);
/// assert_eq!((points.len(), points[2]), (3, 2));
/// assert_eq!(points, (0..3).collect());
/// assert_eq!(std::mem::size_of::<SmallArray<u32, 11>>(), 48);
/// ```
#[derive(Clone)]
pub struct SmallArray<T: Copy + Default, const N: usize>(ArrayRepr<T, N>);

#[derive(Clone)]
enum ArrayRepr<T: Copy + Default, const N: usize> {
    Inline { len: u8, items: [T; N] },
    Heap(Vec<T>),
}

impl<T: Copy + Default, const N: usize> SmallArray<T, N> {
    // The inline length is a u8.
    const FITS: () = assert!(N <= 255, "SmallArray holds at most 255 items in place");

    /// An empty array.
    pub fn new() -> Self {
        let () = Self::FITS;
        SmallArray(ArrayRepr::Inline { len: 0, items: [T::default(); N] })
    }

    /// The `len` items that `items` yields: in place when they fit, filled
    /// without a push (and its branch) per item, since the decoder makes one
    /// of these for every polygon of a mesh.
    #[inline]
    pub(crate) fn from_exact(len: usize, items: impl Iterator<Item = T>) -> Self {
        let () = Self::FITS;
        match u8::try_from(len) {
            Ok(held) if len <= N => {
                let mut a = [T::default(); N];
                for (slot, x) in a.iter_mut().zip(items) {
                    *slot = x;
                }
                SmallArray(ArrayRepr::Inline { len: held, items: a })
            }
            _ => SmallArray(ArrayRepr::Heap(items.collect())),
        }
    }

    /// Add an item at the end; past `N` items they move to the heap.
    pub fn push(&mut self, item: T) {
        match &mut self.0 {
            ArrayRepr::Inline { len, items } if usize::from(*len) < N => {
                items[usize::from(*len)] = item;
                *len += 1;
            }
            ArrayRepr::Inline { items, .. } => {
                let mut v = Vec::with_capacity(N * 2);
                v.extend_from_slice(items);
                v.push(item);
                self.0 = ArrayRepr::Heap(v);
            }
            ArrayRepr::Heap(v) => v.push(item),
        }
    }

    /// The items as a slice.
    #[inline]
    pub fn as_slice(&self) -> &[T] {
        match &self.0 {
            ArrayRepr::Inline { len, items } => &items[..usize::from(*len)],
            ArrayRepr::Heap(v) => v,
        }
    }

    /// The items as a mutable slice.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        match &mut self.0 {
            ArrayRepr::Inline { len, items } => &mut items[..usize::from(*len)],
            ArrayRepr::Heap(v) => v,
        }
    }

    /// The items as a `Vec`.
    pub fn into_vec(self) -> Vec<T> {
        match self.0 {
            ArrayRepr::Inline { .. } => self.as_slice().to_vec(),
            ArrayRepr::Heap(v) => v,
        }
    }
}

impl<T: Copy + Default, const N: usize> Default for SmallArray<T, N> {
    fn default() -> Self {
        SmallArray::new()
    }
}

impl<T: Copy + Default, const N: usize> std::ops::Deref for SmallArray<T, N> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<T: Copy + Default, const N: usize> std::ops::DerefMut for SmallArray<T, N> {
    fn deref_mut(&mut self) -> &mut [T] {
        self.as_mut_slice()
    }
}

impl<T: Copy + Default, const N: usize> From<&[T]> for SmallArray<T, N> {
    fn from(items: &[T]) -> Self {
        SmallArray::from_exact(items.len(), items.iter().copied())
    }
}

impl<T: Copy + Default, const N: usize> From<Vec<T>> for SmallArray<T, N> {
    fn from(v: Vec<T>) -> Self {
        if v.len() <= N {
            SmallArray::from(v.as_slice())
        } else {
            SmallArray(ArrayRepr::Heap(v))
        }
    }
}

impl<T: Copy + Default, const N: usize, const K: usize> From<[T; K]> for SmallArray<T, N> {
    fn from(items: [T; K]) -> Self {
        SmallArray::from(&items[..])
    }
}

impl<T: Copy + Default, const N: usize> FromIterator<T> for SmallArray<T, N> {
    fn from_iter<I: IntoIterator<Item = T>>(iter: I) -> Self {
        let mut a = SmallArray::new();
        a.extend(iter);
        a
    }
}

impl<T: Copy + Default, const N: usize> Extend<T> for SmallArray<T, N> {
    fn extend<I: IntoIterator<Item = T>>(&mut self, iter: I) {
        for item in iter {
            self.push(item);
        }
    }
}

impl<'a, T: Copy + Default, const N: usize> IntoIterator for &'a SmallArray<T, N> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl<'a, T: Copy + Default, const N: usize> IntoIterator for &'a mut SmallArray<T, N> {
    type Item = &'a mut T;
    type IntoIter = std::slice::IterMut<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_mut_slice().iter_mut()
    }
}

// Equal when the items are: where an array holds them is not part of its value.
impl<T: Copy + Default + PartialEq, const N: usize> PartialEq for SmallArray<T, N> {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<T: Copy + Default + Eq, const N: usize> Eq for SmallArray<T, N> {}

impl<T: Copy + Default + std::hash::Hash, const N: usize> std::hash::Hash for SmallArray<T, N> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.as_slice().hash(state);
    }
}

impl<T: Copy + Default + fmt::Debug, const N: usize> fmt::Debug for SmallArray<T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.as_slice()).finish()
    }
}

// ------------------------------------------------------------------ floats

/// The encodings of the float variants (R6, R7, R8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Encoding {
    /// IEEE 754 binary32 (IEEESINGLE).
    IeeeSingle,
    /// IEEE 754 binary64 (IEEEDOUBLE).
    IeeeDouble,
    /// Motorola 68881 96-bit extended (IEEEEXTENDED).
    M68kExtended,
    /// `UWORD length; UBYTE text[length]` (CHARSTRING).
    CharString,
    /// An 8-bit integer (UBYTE).
    UInt8,
    /// A 16-bit integer (UWORDINT).
    UInt16,
    /// A 32-bit integer (ULONGINT).
    UInt32,
}

/// A float value of any variant, keeping every bit: NaN payloads, -0.0, the
/// spare bits of an extended, a CHARSTRING's exact text.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Float {
    /// IEEE 754 binary32, as its bits.
    IeeeSingle(u32),
    /// IEEE 754 binary64, as its bits.
    IeeeDouble(u64),
    /// 68881 96-bit extended, all 96 bits.
    IeeeExtended {
        /// Bits 95..64: sign, 15-bit exponent, 16 spare bits.
        high: u32,
        /// The 64-bit mantissa with its explicit integer bit.
        mantissa: u64,
    },
    /// A number written as text. Boxed, which keeps every `Float` at 16
    /// bytes: text floats are rare, and `[Float; 3]` is in every vertex.
    CharString(Box<Latin1>),
    /// An 8-bit integer n meaning n / divisor.
    UInt8(u8),
    /// A 16-bit integer n meaning n / divisor.
    UInt16(u16),
    /// A 32-bit integer n meaning n / divisor.
    UInt32(u32),
}

impl Default for Float {
    /// +0.0 as IEEESINGLE, the default variant of every kind (R6).
    fn default() -> Self {
        Float::IeeeSingle(0)
    }
}

impl Float {
    /// The encoding of this value's variant.
    pub fn encoding(&self) -> Encoding {
        match self {
            Float::IeeeSingle(_) => Encoding::IeeeSingle,
            Float::IeeeDouble(_) => Encoding::IeeeDouble,
            Float::IeeeExtended { .. } => Encoding::M68kExtended,
            Float::CharString(_) => Encoding::CharString,
            Float::UInt8(_) => Encoding::UInt8,
            Float::UInt16(_) => Encoding::UInt16,
            Float::UInt32(_) => Encoding::UInt32,
        }
    }

    /// The number: exact for IEEE values, the nearest double of an extended,
    /// n itself for integer variants (see `divided`), NaN for text that is not a number.
    pub fn value(&self) -> f64 {
        match self {
            Float::IeeeSingle(bits) => f64::from(f32::from_bits(*bits)),
            Float::IeeeDouble(bits) => f64::from_bits(*bits),
            Float::IeeeExtended { high, mantissa } => extended_to_f64(*high, *mantissa),
            Float::CharString(text) => {
                let s = text.to_string();
                if is_decimal(text.as_bytes()) {
                    s.parse().unwrap_or(f64::NAN)
                } else {
                    f64::NAN
                }
            }
            Float::UInt8(n) => f64::from(*n),
            Float::UInt16(n) => f64::from(*n),
            Float::UInt32(n) => f64::from(*n),
        }
    }

    /// An IEEESINGLE holding `x`, every bit of it.
    ///
    /// ```
    /// assert_eq!(ob3d::Float::from_f32(1.0), ob3d::Float::IeeeSingle(0x3f80_0000));
    /// ```
    pub fn from_f32(x: f32) -> Float {
        Float::IeeeSingle(x.to_bits())
    }

    /// `x` in the variant `encoding`: rounded to the nearest for IEEESINGLE,
    /// exact for IEEEDOUBLE and IEEEEXTENDED, the shortest text that reads
    /// back as `x` for CHARSTRING; for the integer variants `x` is n itself,
    /// and None unless it is a whole number in range (see [`Float::scaled`]).
    ///
    /// ```
    /// use ob3d::{Encoding, Float};
    /// // 1.0 as the 68881 writes it (R7): exponent 0x3FFF, explicit integer bit
    /// let one = Float::from_f64(1.0, Encoding::M68kExtended).unwrap();
    /// assert_eq!(one, Float::IeeeExtended { high: 0x3fff_0000, mantissa: 0x8000_0000_0000_0000 });
    /// assert_eq!(Float::from_f64(0.1, Encoding::CharString).unwrap().value(), 0.1);
    /// assert_eq!(Float::from_f64(256.0, Encoding::UInt8), None);
    /// ```
    pub fn from_f64(x: f64, encoding: Encoding) -> Option<Float> {
        let whole = |max: f64| (x.fract() == 0.0 && (0.0..=max).contains(&x)).then_some(x);
        Some(match encoding {
            Encoding::IeeeSingle => Float::IeeeSingle((x as f32).to_bits()),
            Encoding::IeeeDouble => Float::IeeeDouble(x.to_bits()),
            Encoding::M68kExtended => {
                let (high, mantissa) = f64_to_extended(x);
                Float::IeeeExtended { high, mantissa }
            }
            Encoding::CharString => Float::CharString(Box::new(Latin1(format!("{x:?}").into_bytes()))),
            Encoding::UInt8 => Float::UInt8(whole(255.0)? as u8),
            Encoding::UInt16 => Float::UInt16(whole(65535.0)? as u16),
            Encoding::UInt32 => Float::UInt32(whole(4_294_967_295.0)? as u32),
        })
    }

    /// A value meaning `x` in an integer variant read as n / `divisor` (TIMEBASE,
    /// ATTBASE): n is `x * divisor` rounded; None when it does not fit. Other
    /// variants hold `x` as [`Float::from_f64`] does.
    ///
    /// ```
    /// use ob3d::{Encoding, Float};
    /// assert_eq!(Float::scaled(0.5, 255.0, Encoding::UInt8), Some(Float::UInt8(128)));
    /// ```
    pub fn scaled(x: f64, divisor: f64, encoding: Encoding) -> Option<Float> {
        match encoding {
            Encoding::UInt8 | Encoding::UInt16 | Encoding::UInt32 => Float::from_f64((x * divisor).round(), encoding),
            _ => Float::from_f64(x, encoding),
        }
    }

    /// n / divisor for the integer variants (TIMEBASE, ATTBASE); the value otherwise.
    pub fn divided(&self, divisor: f64) -> f64 {
        match self {
            Float::UInt8(_) | Float::UInt16(_) | Float::UInt32(_) => self.value() / divisor,
            _ => self.value(),
        }
    }
}

/// The exact 68881 extended encoding of a double (R7), spare bits zero: (bits 95..64, mantissa).
fn f64_to_extended(x: f64) -> (u32, u64) {
    let bits = x.to_bits();
    let sign = ((bits >> 63) as u32) << 31;
    let exp = ((bits >> 52) & 0x7FF) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    if exp == 0x7FF {
        return (sign | 0x7FFF << 16, 1u64 << 63 | frac << 11);
    }
    let (frac, exp) = match exp {
        0 if frac == 0 => return (sign, 0),
        0 => {
            // a denormal: normalise it, as the 68881's explicit integer bit lets it be
            let shift = frac.leading_zeros() as i32 - 11;
            (frac << shift, 1 - shift)
        }
        _ => (frac | 1u64 << 52, exp),
    };
    (sign | ((exp - 1023 + 16383) as u32) << 16, frac << 11)
}

/// The nearest double of a 68881 extended value (R7), rounding half to even:
/// value = mantissa * 2^(exponent - 16383 - 63) for every finite exponent.
pub fn extended_to_f64(high: u32, mantissa: u64) -> f64 {
    let negative = high >> 31 != 0;
    let exponent = ((high >> 16) & 0x7FFF) as i32;
    let sign = if negative { 1u64 << 63 } else { 0 };
    if exponent == 0x7FFF {
        if mantissa & 0x7FFF_FFFF_FFFF_FFFF == 0 {
            return if negative { f64::NEG_INFINITY } else { f64::INFINITY };
        }
        return f64::NAN;
    }
    if mantissa == 0 {
        return f64::from_bits(sign);
    }
    let shift = mantissa.leading_zeros() as i32;
    let m = mantissa << shift;
    let mut e = exponent - 16383 - shift;
    let bits = if e > 1023 {
        0x7FF0_0000_0000_0000
    } else if e >= -1022 {
        let mut q = m >> 11;
        let rem = m & 0x7FF;
        if rem > 0x400 || (rem == 0x400 && q & 1 == 1) {
            q += 1;
        }
        if q == 1 << 53 {
            q >>= 1;
            e += 1;
        }
        if e > 1023 {
            0x7FF0_0000_0000_0000
        } else {
            ((e + 1023) as u64) << 52 | (q & 0x000F_FFFF_FFFF_FFFF)
        }
    } else {
        let s = -1011 - e;
        if s > 64 {
            0
        } else {
            let (mut k, rem, half) =
                if s == 64 { (0, m, 1u64 << 63) } else { (m >> s, m & ((1u64 << s) - 1), 1u64 << (s - 1)) };
            if rem > half || (rem == half && k & 1 == 1) {
                k += 1;
            }
            k
        }
    };
    f64::from_bits(sign | bits)
}

/// R8: `[+-]?(digits[.digits*]|.digits)([eE][+-]?digits)?` and nothing else.
pub(crate) fn is_decimal(s: &[u8]) -> bool {
    let mut i = 0;
    let at = |i: usize| s.get(i).copied().unwrap_or(0);
    if at(i) == b'+' || at(i) == b'-' {
        i += 1;
    }
    let mut digits = 0;
    while at(i).is_ascii_digit() {
        i += 1;
        digits += 1;
    }
    if at(i) == b'.' {
        i += 1;
        while at(i).is_ascii_digit() {
            i += 1;
            digits += 1;
        }
    }
    if digits == 0 {
        return false;
    }
    if at(i) == b'e' || at(i) == b'E' {
        i += 1;
        if at(i) == b'+' || at(i) == b'-' {
            i += 1;
        }
        let mut exp = 0;
        while at(i).is_ascii_digit() {
            i += 1;
            exp += 1;
        }
        if exp == 0 {
            return false;
        }
    }
    i == s.len()
}

// ------------------------------------------------------------------ reading

/// A bounded cursor.  `limit` is the current chunk's end: counts are checked
/// against it (R28).  `end` is where the bytes in memory stop, and every read
/// checks it: the chunk's end when the whole file is in memory, or the end of
/// a streaming window, where running short sets `starved` (the caller loads
/// more and decodes the record again) instead of being the file's error.
pub(crate) struct Reader<'a> {
    buf: &'a [u8],
    pub pos: usize,
    pub end: usize,
    pub limit: usize,
    pub starved: bool,
}

impl<'a> Reader<'a> {
    /// The bytes it reads, whole.
    pub(crate) fn bytes(&self) -> &'a [u8] {
        self.buf
    }

    pub(crate) fn new(buf: &'a [u8], pos: usize, end: usize) -> Self {
        Reader { buf, pos, end, limit: end, starved: false }
    }

    /// A reader over a streaming window: bytes to `end`, the chunk to `limit`.
    pub(crate) fn window(buf: &'a [u8], pos: usize, end: usize, limit: usize) -> Self {
        Reader { buf, pos, end, limit, starved: false }
    }

    /// n bytes are needed and fewer are in memory: the window's end, or the file's error.
    #[cold]
    #[inline(never)]
    fn short<T>(&mut self, n: usize, path: &str) -> Result<T, Error> {
        if self.end < self.limit {
            self.starved = true;
        }
        let left = self.end.saturating_sub(self.pos);
        messages::short(self.pos, path, n as u64, left as u64)
    }

    #[inline]
    fn take(&mut self, n: usize, path: &str) -> Result<&'a [u8], Error> {
        let left = self.end.saturating_sub(self.pos);
        if left < n {
            return self.short(n, path);
        }
        match self.buf.get(self.pos..self.pos + n) {
            Some(bytes) => {
                self.pos += n;
                Ok(bytes)
            }
            None => self.past_input(n, path),
        }
    }

    /// `end` lies past the bytes held: a caller's bug, never a file's, so out of the hot path.
    #[cold]
    #[inline(never)]
    fn past_input<T>(&self, n: usize, path: &str) -> Result<T, Error> {
        fail(Category::Truncated, self.pos, path, format!("{n} bytes needed past the input"))
    }

    #[inline]
    pub(crate) fn u8(&mut self, path: &str) -> Result<u8, Error> {
        let b = self.take(1, path)?;
        Ok(b.first().copied().unwrap_or(0))
    }

    #[inline]
    pub(crate) fn u16(&mut self, path: &str) -> Result<u16, Error> {
        let b = self.take(2, path)?;
        let mut a = [0u8; 2];
        a.copy_from_slice(b);
        Ok(u16::from_be_bytes(a))
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    #[inline]
    pub(crate) fn i8(&mut self, path: &str) -> Result<i8, Error> {
        Ok(self.u8(path)? as i8)
    }

    #[inline]
    pub(crate) fn i16(&mut self, path: &str) -> Result<i16, Error> {
        Ok(self.u16(path)? as i16)
    }

    #[inline]
    /// A count of 1, 2 or 4 bytes, the schema's `count_type`.
    pub(crate) fn count(&mut self, size: usize, path: &str) -> Result<u32, Error> {
        match size {
            1 => self.u8(path).map(u32::from),
            2 => self.u16(path).map(u32::from),
            _ => self.u32(path),
        }
    }

    #[inline]
    pub(crate) fn u32(&mut self, path: &str) -> Result<u32, Error> {
        let b = self.take(4, path)?;
        let mut a = [0u8; 4];
        a.copy_from_slice(b);
        Ok(u32::from_be_bytes(a))
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    #[inline]
    pub(crate) fn i32(&mut self, path: &str) -> Result<i32, Error> {
        Ok(self.u32(path)? as i32)
    }

    /// R28: n elements of at least `elem_min` bytes must fit in what remains.
    #[inline]
    pub(crate) fn check_count(&self, n: u64, elem_min: u64, path: &str, what: &str) -> Result<(), Error> {
        let left = self.limit.saturating_sub(self.pos) as u64;
        // n < 2^32 and elem_min is a few bytes: the product cannot overflow.
        if n.saturating_mul(elem_min) > left {
            return self.too_many(n, elem_min, path, what);
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn too_many(&self, n: u64, elem_min: u64, path: &str, what: &str) -> Result<(), Error> {
        let left = self.limit.saturating_sub(self.pos) as u64;
        let need = n.saturating_mul(elem_min);
        messages::count_too_large(self.pos, path, what, n, need, left)
    }

    #[inline]
    fn ints<T, const N: usize>(&mut self, n: u32, path: &str, conv: fn([u8; N]) -> T) -> Result<Vec<T>, Error> {
        let bytes = self.take(n as usize * N, path)?;
        Ok(bytes
            .chunks_exact(N)
            .map(|c| {
                let mut a = [0u8; N];
                a.copy_from_slice(c);
                conv(a)
            })
            .collect())
    }

    /// n integers of a variable-length array, up to `N` of them held in place.
    #[inline]
    pub(crate) fn int_list<T: BeInt + Default, const N: usize>(
        &mut self,
        n: u32,
        path: &str,
    ) -> Result<SmallArray<T, N>, Error> {
        let bytes = self.take(n as usize * T::SIZE, path)?;
        Ok(SmallArray::from_exact(n as usize, bytes.chunks_exact(T::SIZE).map(T::from_be)))
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    pub(crate) fn u8s(&mut self, n: u32, path: &str) -> Result<Vec<u8>, Error> {
        self.ints::<u8, 1>(n, path, |a| a[0])
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    pub(crate) fn u16s(&mut self, n: u32, path: &str) -> Result<Vec<u16>, Error> {
        self.ints(n, path, u16::from_be_bytes)
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    pub(crate) fn i8s(&mut self, n: u32, path: &str) -> Result<Vec<i8>, Error> {
        self.ints(n, path, i8::from_be_bytes)
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    pub(crate) fn i16s(&mut self, n: u32, path: &str) -> Result<Vec<i16>, Error> {
        self.ints(n, path, i16::from_be_bytes)
    }

    #[inline]
    pub(crate) fn u32s(&mut self, n: u32, path: &str) -> Result<Vec<u32>, Error> {
        self.ints(n, path, u32::from_be_bytes)
    }

    // Generic: present for schemas whose fields use this type.
    #[allow(dead_code)]
    pub(crate) fn i32s(&mut self, n: u32, path: &str) -> Result<Vec<i32>, Error> {
        self.ints(n, path, i32::from_be_bytes)
    }

    /// n bytes of text; too-large when they run past the chunk.
    pub(crate) fn text(&mut self, n: u64, path: &str) -> Result<Latin1, Error> {
        let left = self.limit.saturating_sub(self.pos) as u64;
        if n > left {
            return messages::text_too_large(self.pos, path, n, left);
        }
        Ok(Latin1(self.take(n as usize, path)?.to_vec()))
    }

    /// R12: the text ends in a newline and has `declared` lines.
    pub(crate) fn check_lines(&self, text: &Latin1, declared: u64, offset: usize, path: &str) -> Result<(), Error> {
        let bytes = text.as_bytes();
        if bytes.last().is_some_and(|&b| b != b'\n') {
            return messages::lines_no_newline(offset, path);
        }
        let lines = bytes.iter().filter(|&&b| b == b'\n').count() as u64;
        if lines != declared {
            return messages::lines_count(offset, path, declared, lines);
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn float(&mut self, enc: Encoding, path: &str) -> Result<Float, Error> {
        Ok(match enc {
            Encoding::IeeeSingle => Float::IeeeSingle(self.u32(path)?),
            Encoding::IeeeDouble => {
                let b = self.take(8, path)?;
                let mut a = [0u8; 8];
                a.copy_from_slice(b);
                Float::IeeeDouble(u64::from_be_bytes(a))
            }
            Encoding::M68kExtended => {
                let b = self.take(12, path)?;
                let mut hi = [0u8; 4];
                let mut lo = [0u8; 8];
                hi.copy_from_slice(b.get(..4).unwrap_or(&[0; 4]));
                lo.copy_from_slice(b.get(4..).unwrap_or(&[0; 8]));
                Float::IeeeExtended { high: u32::from_be_bytes(hi), mantissa: u64::from_be_bytes(lo) }
            }
            Encoding::CharString => {
                let n = self.u16(path)?;
                Float::CharString(Box::new(self.text(u64::from(n), path)?))
            }
            Encoding::UInt8 => Float::UInt8(self.u8(path)?),
            Encoding::UInt16 => Float::UInt16(self.u16(path)?),
            Encoding::UInt32 => Float::UInt32(self.u32(path)?),
        })
    }

    /// n floats; fixed-size variants are checked as one block, as in every codec.
    pub(crate) fn floats(&mut self, enc: Encoding, n: u32, path: &str) -> Result<Vec<Float>, Error> {
        if let Some(size) = fixed_size(enc) {
            if self.end.saturating_sub(self.pos) < size * n as usize {
                return self.short(size * n as usize, path);
            }
        }
        let mut out = Vec::with_capacity(n as usize);
        for _ in 0..n {
            out.push(self.float(enc, path)?);
        }
        Ok(out)
    }

    #[inline]
    pub(crate) fn float_array<const N: usize>(&mut self, enc: Encoding, path: &str) -> Result<[Float; N], Error> {
        if let Some(size) = fixed_size(enc) {
            if self.end.saturating_sub(self.pos) < size * N {
                return self.short(size * N, path);
            }
        }
        // No temporary Vec: fixed arrays are the hot path of mesh files.
        let mut out: [Float; N] = std::array::from_fn(|_| Float::default());
        for slot in out.iter_mut() {
            *slot = self.float(enc, path)?;
        }
        Ok(out)
    }

    pub(crate) fn int_array<T: Copy + Default, const N: usize>(&mut self, v: Vec<T>) -> [T; N] {
        let mut a = [T::default(); N];
        for (slot, x) in a.iter_mut().zip(v) {
            *slot = x;
        }
        a
    }
}

// ------------------------------------------------------------------ views

/// A float read where it lies in the file (the zero-copy [`crate::View`]):
/// a [`Float`] whose CHARSTRING text is borrowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum FloatRef<'a> {
    /// IEEE 754 binary32, as its bits.
    IeeeSingle(u32),
    /// IEEE 754 binary64, as its bits.
    IeeeDouble(u64),
    /// 68881 96-bit extended, all 96 bits.
    IeeeExtended {
        /// Bits 95..64: sign, 15-bit exponent, 16 spare bits.
        high: u32,
        /// The 64-bit mantissa with its explicit integer bit.
        mantissa: u64,
    },
    /// A number written as text, as the file holds it.
    CharString(&'a [u8]),
    /// An 8-bit integer n meaning n / divisor.
    UInt8(u8),
    /// A 16-bit integer n meaning n / divisor.
    UInt16(u16),
    /// A 32-bit integer n meaning n / divisor.
    UInt32(u32),
}

impl FloatRef<'_> {
    /// The same value as an owned [`Float`].
    pub fn to_float(&self) -> Float {
        match *self {
            FloatRef::IeeeSingle(b) => Float::IeeeSingle(b),
            FloatRef::IeeeDouble(b) => Float::IeeeDouble(b),
            FloatRef::IeeeExtended { high, mantissa } => Float::IeeeExtended { high, mantissa },
            FloatRef::CharString(t) => Float::CharString(Box::new(Latin1(t.to_vec()))),
            FloatRef::UInt8(n) => Float::UInt8(n),
            FloatRef::UInt16(n) => Float::UInt16(n),
            FloatRef::UInt32(n) => Float::UInt32(n),
        }
    }

    /// The nearest f64, as [`Float::value`] gives it.
    pub fn value(&self) -> f64 {
        self.to_float().value()
    }
}

/// The big-endian integer types an [`Ints`] view holds.
pub trait BeInt: Copy + 'static {
    /// Bytes of one.
    const SIZE: usize;
    /// The value of its first `SIZE` bytes (the view has checked they are there).
    fn from_be(bytes: &[u8]) -> Self;
}

macro_rules! be_int {
    ($($t:ty),*) => {$(
        impl BeInt for $t {
            const SIZE: usize = std::mem::size_of::<$t>();
            #[inline]
            fn from_be(bytes: &[u8]) -> Self {
                <$t>::from_be_bytes(be_at(bytes, 0))
            }
        }
    )*};
}
be_int!(u8, i8, u16, i16, u32, i32);

/// Integers read where they lie: `len()` big-endian values of type `T`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ints<'a, T> {
    bytes: &'a [u8],
    marker: std::marker::PhantomData<T>,
}

impl<'a, T: BeInt> Ints<'a, T> {
    /// How many.
    pub fn len(&self) -> usize {
        self.bytes.len() / T::SIZE
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    /// The `i`th, if there is one.
    pub fn get(&self, i: usize) -> Option<T> {
        self.bytes.get(i * T::SIZE..(i + 1) * T::SIZE).map(T::from_be)
    }

    /// Each, in order.
    pub fn iter(&self) -> impl Iterator<Item = T> + 'a {
        self.bytes.chunks_exact(T::SIZE).map(T::from_be)
    }
}

/// Floats of one variant read where they lie.  Elements of a fixed-size
/// variant are found by index; CHARSTRINGs differ in size, so `get` walks
/// to its element and `iter` visits them in order at no extra cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Floats<'a> {
    bytes: &'a [u8],
    count: u32,
    encoding: Encoding,
}

impl<'a> Floats<'a> {
    /// How many.
    pub fn len(&self) -> usize {
        self.count as usize
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Their variant's encoding.
    pub fn encoding(&self) -> Encoding {
        self.encoding
    }

    /// Each, in order.
    pub fn iter(&self) -> FloatsIter<'a> {
        FloatsIter { rest: self.bytes, left: self.count, encoding: self.encoding }
    }

    /// The `i`th, if there is one.
    pub fn get(&self, i: usize) -> Option<FloatRef<'a>> {
        match fixed_size(self.encoding) {
            Some(size) => self.bytes.get(i * size..).map(|b| float_at(self.encoding, b).0),
            None => self.iter().nth(i),
        }
    }
}

/// The floats of a [`Floats`] view, in order.
#[derive(Debug, Clone)]
pub struct FloatsIter<'a> {
    rest: &'a [u8],
    left: u32,
    encoding: Encoding,
}

impl<'a> Iterator for FloatsIter<'a> {
    type Item = FloatRef<'a>;

    #[inline(always)]
    fn next(&mut self) -> Option<FloatRef<'a>> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        let (value, size) = float_at(self.encoding, self.rest);
        self.rest = self.rest.get(size..).unwrap_or(&[]);
        Some(value)
    }
}

fn be_at<const N: usize>(bytes: &[u8], at: usize) -> [u8; N] {
    let mut a = [0u8; N];
    if let Some(b) = bytes.get(at..at + N) {
        a.copy_from_slice(b);
    }
    a
}

/// The float of encoding `enc` at the start of `bytes` (checked by the view), and its size.
#[inline(always)]
fn float_at(enc: Encoding, bytes: &[u8]) -> (FloatRef<'_>, usize) {
    match enc {
        Encoding::IeeeSingle => (FloatRef::IeeeSingle(u32::from_be_bytes(be_at(bytes, 0))), 4),
        Encoding::IeeeDouble => (FloatRef::IeeeDouble(u64::from_be_bytes(be_at(bytes, 0))), 8),
        Encoding::M68kExtended => (
            FloatRef::IeeeExtended {
                high: u32::from_be_bytes(be_at(bytes, 0)),
                mantissa: u64::from_be_bytes(be_at(bytes, 4)),
            },
            12,
        ),
        Encoding::CharString => {
            let n = usize::from(u16::from_be_bytes(be_at(bytes, 0)));
            (FloatRef::CharString(bytes.get(2..2 + n).unwrap_or(&[])), 2 + n)
        }
        Encoding::UInt8 => (FloatRef::UInt8(bytes.first().copied().unwrap_or(0)), 1),
        Encoding::UInt16 => (FloatRef::UInt16(u16::from_be_bytes(be_at(bytes, 0))), 2),
        Encoding::UInt32 => (FloatRef::UInt32(u32::from_be_bytes(be_at(bytes, 0))), 4),
    }
}

/// The view's readers: the decoder's checks in its order, nothing copied.
impl<'a> Reader<'a> {
    pub(crate) fn text_ref(&mut self, n: u64, path: &str) -> Result<&'a [u8], Error> {
        let left = self.limit.saturating_sub(self.pos) as u64;
        if n > left {
            return messages::text_too_large(self.pos, path, n, left);
        }
        self.take(n as usize, path)
    }

    pub(crate) fn ints_ref<T: BeInt>(&mut self, n: u32, path: &str) -> Result<Ints<'a, T>, Error> {
        let bytes = self.take(n as usize * T::SIZE, path)?;
        Ok(Ints { bytes, marker: std::marker::PhantomData })
    }

    pub(crate) fn int_array_ref<T: BeInt + Default, const N: usize>(&mut self, path: &str) -> Result<[T; N], Error> {
        let ints = self.ints_ref::<T>(N as u32, path)?;
        let mut a = [T::default(); N];
        for (slot, x) in a.iter_mut().zip(ints.iter()) {
            *slot = x;
        }
        Ok(a)
    }

    #[inline(always)]
    pub(crate) fn floats_ref(&mut self, enc: Encoding, n: u32, path: &str) -> Result<Floats<'a>, Error> {
        let start = self.pos;
        match fixed_size(enc) {
            Some(size) => {
                self.take(size * n as usize, path)?;
            }
            None => {
                for _ in 0..n {
                    let len = self.u16(path)?;
                    self.text_ref(u64::from(len), path)?;
                }
            }
        }
        let bytes = self.buf.get(start..self.pos).unwrap_or(&[]);
        Ok(Floats { bytes, count: n, encoding: enc })
    }

    #[inline(always)]
    pub(crate) fn float_ref(&mut self, enc: Encoding, path: &str) -> Result<FloatRef<'a>, Error> {
        Ok(self.floats_ref(enc, 1, path)?.iter().next().unwrap_or(FloatRef::IeeeSingle(0)))
    }

    #[inline(always)]
    pub(crate) fn float_refs<const N: usize>(&mut self, enc: Encoding, path: &str) -> Result<[FloatRef<'a>; N], Error> {
        let floats = self.floats_ref(enc, N as u32, path)?;
        let mut a = [FloatRef::IeeeSingle(0); N];
        for (slot, x) in a.iter_mut().zip(floats.iter()) {
            *slot = x;
        }
        Ok(a)
    }

    /// R12 on text the view borrows: as [`Reader::check_lines`].
    pub(crate) fn check_lines_ref(&self, text: &[u8], declared: u64, offset: usize, path: &str) -> Result<(), Error> {
        if text.last().is_some_and(|&b| b != b'\n') {
            return messages::lines_no_newline(offset, path);
        }
        let lines = text.iter().filter(|&&b| b == b'\n').count() as u64;
        if lines != declared {
            return messages::lines_count(offset, path, declared, lines);
        }
        Ok(())
    }
}

fn fixed_size(enc: Encoding) -> Option<usize> {
    match enc {
        Encoding::IeeeSingle | Encoding::UInt32 => Some(4),
        Encoding::IeeeDouble => Some(8),
        Encoding::M68kExtended => Some(12),
        Encoding::UInt8 => Some(1),
        Encoding::UInt16 => Some(2),
        Encoding::CharString => None,
    }
}

// ------------------------------------------------------------------ writing

fn encoding_name(enc: Encoding) -> &'static str {
    match enc {
        Encoding::IeeeSingle => "ieee-single",
        Encoding::IeeeDouble => "ieee-double",
        Encoding::M68kExtended => "m68k-extended",
        Encoding::CharString => "charstring",
        Encoding::UInt8 => "uint8",
        Encoding::UInt16 => "uint16",
        Encoding::UInt32 => "uint32",
    }
}

/// Write float values of encoding `enc`; a problem when one is of another variant.
pub(crate) fn write_floats(out: &mut Vec<u8>, enc: Encoding, values: &[Float], field: &str) -> Result<(), Problem> {
    for v in values {
        if v.encoding() != enc {
            return Err(messages::model_float_variant(field, encoding_name(v.encoding()), encoding_name(enc)));
        }
        match v {
            Float::IeeeSingle(b) | Float::UInt32(b) => out.extend_from_slice(&b.to_be_bytes()),
            Float::IeeeDouble(b) => out.extend_from_slice(&b.to_be_bytes()),
            Float::IeeeExtended { high, mantissa } => {
                out.extend_from_slice(&high.to_be_bytes());
                out.extend_from_slice(&mantissa.to_be_bytes());
            }
            Float::CharString(text) => {
                let n = u16::try_from(text.0.len()).map_err(|_| messages::model_charstring_long(field))?;
                out.extend_from_slice(&n.to_be_bytes());
                out.extend_from_slice(&text.0);
            }
            Float::UInt8(n) => out.push(*n),
            Float::UInt16(n) => out.extend_from_slice(&n.to_be_bytes()),
        }
    }
    Ok(())
}

/// R12 on encode: the text's line count; a problem when it does not end in a newline.
pub(crate) fn line_count(text: &Latin1, field: &str) -> Result<u64, Problem> {
    if text.0.last().is_some_and(|&b| b != b'\n') {
        return Err(messages::model_no_newline(field));
    }
    Ok(text.0.iter().filter(|&&b| b == b'\n').count() as u64)
}

// ------------------------------------------------------------------ OB3D-JSON writing

const HEX: &[u8; 16] = b"0123456789abcdef";

/// A canonical OB3D-JSON string of ISO-8859-1 bytes (docs/ob3d-json.md).
pub(crate) fn json_string(out: &mut String, bytes: &[u8]) {
    out.reserve(bytes.len() + 2);
    out.push('"');
    for &c in bytes {
        match c {
            b'"' => out.push_str("\\\""),
            b'\\' => out.push_str("\\\\"),
            b'\n' => out.push_str("\\n"),
            0x20..=0x7E => out.push(char::from(c)),
            _ => {
                out.push_str("\\u00");
                out.push(char::from(HEX[usize::from(c >> 4)]));
                out.push(char::from(HEX[usize::from(c & 15)]));
            }
        }
    }
    out.push('"');
}

/// A float value's canonical OB3D-JSON token.
pub(crate) fn json_float(out: &mut String, v: &Float) {
    use std::fmt::Write;
    let _ = match v {
        Float::IeeeSingle(b) => write!(out, "\"{b:08x}\""),
        Float::IeeeDouble(b) => write!(out, "\"{b:016x}\""),
        Float::IeeeExtended { high, mantissa } => write!(out, "\"{high:08x}{mantissa:016x}\""),
        Float::CharString(text) => {
            json_string(out, text.as_bytes());
            Ok(())
        }
        Float::UInt8(n) => write!(out, "{n}"),
        Float::UInt16(n) => write!(out, "{n}"),
        Float::UInt32(n) => write!(out, "{n}"),
    };
}

pub(crate) fn json_floats_out(out: &mut String, values: &[Float]) {
    out.push('[');
    for (k, v) in values.iter().enumerate() {
        if k > 0 {
            out.push(',');
        }
        json_float(out, v);
    }
    out.push(']');
}

pub(crate) fn json_num<T: fmt::Display>(out: &mut String, v: T) {
    use std::fmt::Write;
    let _ = write!(out, "{v}");
}

pub(crate) fn json_ints_out<T: fmt::Display + Copy>(out: &mut String, values: &[T]) {
    out.push('[');
    for (k, v) in values.iter().enumerate() {
        if k > 0 {
            out.push(',');
        }
        json_num(out, *v);
    }
    out.push(']');
}

pub(crate) fn json_hex(out: &mut String, bytes: &[u8]) {
    out.reserve(bytes.len() * 2 + 2);
    out.push('"');
    for &b in bytes {
        out.push(char::from(HEX[usize::from(b >> 4)]));
        out.push(char::from(HEX[usize::from(b & 15)]));
    }
    out.push('"');
}

/// A count written `size` bytes wide (1, 2 or 4); a problem at `field` when it does not fit.
pub(crate) fn put_count(out: &mut Vec<u8>, n: usize, size: usize, field: &str) -> Result<(), Problem> {
    let bits = 8 * size;
    if (n as u64) >> bits != 0 {
        return Err(messages::model_int_range(field, n as i64, bits as u64, "unsigned"));
    }
    let bytes = (n as u32).to_be_bytes();
    out.extend_from_slice(bytes.get(4 - size..).unwrap_or(&bytes));
    Ok(())
}

// ------------------------------------------------------------------ JSON reading

/// A parsed JSON value: strings as ISO-8859-1 bytes (code points above U+00FF
/// are refused), integers only (OB3D-JSON holds no other numbers).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Json {
    Null,
    Bool(bool),
    Int(i64),
    Str(Vec<u8>),
    Array(Vec<Json>),
    Object(Vec<(Vec<u8>, Json)>),
}

const MAX_DEPTH: usize = 64;

struct JsonParser<'a> {
    s: &'a [u8],
    pos: usize,
}

// One reader behaviour for every codec (docs/ob3d-json.md, "Reading"): the
// first problem met left to right, at a byte offset, in the same words.
impl JsonParser<'_> {
    fn fail_at<T>(&self, what: &str, at: usize) -> Result<T, Problem> {
        Err(messages::json_syntax("", what, at as u64))
    }

    fn fail<T>(&self, what: &str) -> Result<T, Problem> {
        self.fail_at(what, self.pos)
    }

    /// Where a token is due: the end of the text is messages::P_UNEXPECTED_END, anything else `what`.
    fn fail_due<T>(&self, what: &str) -> Result<T, Problem> {
        self.fail(if self.pos >= self.s.len() { messages::P_UNEXPECTED_END } else { what })
    }

    fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }

    fn ws(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.pos += 1;
        }
    }

    fn string(&mut self) -> Result<Vec<u8>, Problem> {
        self.pos += 1;
        let mut out = Vec::new();
        loop {
            let at = self.pos;
            let Some(c) = self.peek() else { return self.fail(messages::P_UNTERMINATED_STRING) };
            let cp: u32 = match c {
                b'"' => {
                    self.pos += 1;
                    return Ok(out);
                }
                b'\\' => {
                    let Some(&e) = self.s.get(at + 1) else {
                        return self.fail_at(messages::P_UNTERMINATED_STRING, self.s.len());
                    };
                    let cp = match e {
                        b'"' => 0x22,
                        b'\\' => 0x5C,
                        b'/' => 0x2F,
                        b'b' => 8,
                        b'f' => 12,
                        b'n' => 10,
                        b'r' => 13,
                        b't' => 9,
                        b'u' => {
                            let digits = self.s.get(at + 2..).unwrap_or(&[]);
                            let digits = digits.get(..4).unwrap_or(digits);
                            let mut v: u32 = 0;
                            for &d in digits {
                                let Some(h) = char::from(d).to_digit(16) else {
                                    return self.fail_at(messages::P_BAD_U_ESCAPE, at);
                                };
                                v = v * 16 + h;
                            }
                            if digits.len() < 4 {
                                return self.fail_at(messages::P_UNTERMINATED_STRING, self.s.len());
                            }
                            if v > 0xFF {
                                return self.fail_at(messages::P_OUTSIDE_LATIN1, at);
                            }
                            self.pos += 4;
                            v
                        }
                        _ => return self.fail_at(messages::P_BAD_ESCAPE, at),
                    };
                    self.pos += 2;
                    cp
                }
                0..=0x1F => return self.fail(messages::P_CONTROL_CHARACTER),
                0x20..=0x7F => {
                    self.pos += 1;
                    u32::from(c)
                }
                0xC2 | 0xC3 => {
                    let next = self.s.get(at + 1).copied().unwrap_or(0);
                    if next & 0xC0 != 0x80 {
                        return self.fail(messages::P_BAD_UTF8);
                    }
                    self.pos += 2;
                    (u32::from(c & 0x1F) << 6) | u32::from(next & 0x3F)
                }
                0xC4..=0xF4 => return self.fail(messages::P_OUTSIDE_LATIN1),
                _ => return self.fail(messages::P_BAD_UTF8),
            };
            match u8::try_from(cp) {
                Ok(b) => out.push(b),
                Err(_) => return self.fail_at(messages::P_OUTSIDE_LATIN1, at),
            }
        }
    }

    fn number(&mut self) -> Result<Json, Problem> {
        let start = self.pos;
        let negative = self.peek() == Some(b'-');
        if negative {
            self.pos += 1;
        }
        let first = self.pos;
        let mut v: Option<i64> = Some(0);
        while let Some(d @ b'0'..=b'9') = self.peek() {
            v = v.and_then(|v| v.checked_mul(10)).and_then(|v| v.checked_add(i64::from(d - b'0')));
            self.pos += 1;
        }
        if self.pos == first {
            return self.fail_at(messages::P_BAD_NUMBER, start);
        }
        if self.s.get(first) == Some(&b'0') && self.pos - first > 1 {
            return self.fail_at(messages::P_LEADING_ZERO, start);
        }
        if matches!(self.peek(), Some(b'.' | b'e' | b'E')) {
            return self.fail_at(messages::P_NON_INTEGER, start);
        }
        match v {
            Some(v) => Ok(Json::Int(if negative { -v } else { v })),
            None => self.fail_at(messages::P_INTEGER_RANGE, start),
        }
    }

    fn container(&mut self, object: bool, depth: usize) -> Result<Json, Problem> {
        let close = if object { b'}' } else { b']' };
        self.pos += 1;
        let mut items = Vec::new();
        let mut pairs = Vec::new();
        let mut key_pos = Vec::new();
        self.ws();
        if self.peek() == Some(close) {
            self.pos += 1;
        } else {
            loop {
                self.ws();
                if object {
                    if self.peek() != Some(b'"') {
                        return self.fail_due(messages::P_KEY_NOT_STRING);
                    }
                    key_pos.push(self.pos);
                    let key = self.string()?;
                    self.ws();
                    if self.peek() != Some(b':') {
                        return self.fail_due(messages::P_MISSING_COLON);
                    }
                    self.pos += 1;
                    let v = self.value(depth)?;
                    pairs.push((key, v));
                } else {
                    items.push(self.value(depth)?);
                }
                self.ws();
                match self.peek() {
                    Some(b',') => self.pos += 1,
                    Some(c) if c == close => {
                        self.pos += 1;
                        break;
                    }
                    _ => {
                        return self.fail_due(if object {
                            messages::P_MISSING_COMMA_OBJECT
                        } else {
                            messages::P_MISSING_COMMA_ARRAY
                        })
                    }
                }
            }
        }
        if !object {
            return Ok(Json::Array(items));
        }
        // the earliest key that repeats an earlier one, found in O(n log n)
        let mut order: Vec<usize> = (0..pairs.len()).collect();
        order.sort_by(|&a, &b| pairs[a].0.cmp(&pairs[b].0).then(a.cmp(&b)));
        let repeated = order.windows(2).filter(|w| pairs[w[0]].0 == pairs[w[1]].0).map(|w| w[1]).min();
        if let Some(i) = repeated {
            return self.fail_at(messages::P_DUPLICATE_KEY, key_pos[i]);
        }
        Ok(Json::Object(pairs))
    }

    fn value(&mut self, depth: usize) -> Result<Json, Problem> {
        self.ws();
        match self.peek() {
            None => self.fail(messages::P_UNEXPECTED_END),
            Some(c @ (b'{' | b'[')) => {
                if depth >= MAX_DEPTH {
                    return self.fail(messages::P_NESTING_TOO_DEEP);
                }
                self.container(c == b'{', depth + 1)
            }
            Some(b'"') => Ok(Json::Str(self.string()?)),
            Some(b'-' | b'0'..=b'9') => self.number(),
            Some(_) => {
                for (word, value) in [("true", Json::Bool(true)), ("false", Json::Bool(false)), ("null", Json::Null)] {
                    if self.s.get(self.pos..self.pos + word.len()) == Some(word.as_bytes()) {
                        self.pos += word.len();
                        return Ok(value);
                    }
                }
                self.fail(messages::P_UNEXPECTED_CHARACTER)
            }
        }
    }
}

pub(crate) fn json_parse(text: &[u8]) -> Result<Json, Problem> {
    let mut p = JsonParser { s: text, pos: 0 };
    let v = p.value(0)?;
    p.ws();
    if p.pos != text.len() {
        return p.fail(messages::P_TEXT_AFTER);
    }
    Ok(v)
}

pub(crate) fn json_get<'j>(obj: &'j Json, key: &str) -> Option<&'j Json> {
    match obj {
        Json::Object(pairs) => pairs.iter().find(|(k, _)| k.as_slice() == key.as_bytes()).map(|(_, v)| v),
        _ => None,
    }
}

/// The value of `key`, which `json_expect_keys` has shown to be there.
pub(crate) fn json_field<'j>(obj: &'j Json, key: &str) -> Result<&'j Json, Problem> {
    json_get(obj, key).ok_or_else(|| messages::json_missing_key("", key))
}

/// The object holds exactly these keys, in any order.
pub(crate) fn json_expect_keys(obj: &Json, keys: &[&str]) -> Result<(), Problem> {
    let pairs = match obj {
        Json::Object(pairs) => pairs,
        _ => return Err(messages::json_expected_object("")),
    };
    for key in keys {
        if json_get(obj, key).is_none() {
            return Err(messages::json_missing_key("", key));
        }
    }
    if pairs.len() != keys.len() {
        return Err(messages::json_unexpected_keys(""));
    }
    Ok(())
}

pub(crate) fn json_int(v: &Json, lo: i64, hi: i64, field: &str) -> Result<i64, Problem> {
    match v {
        Json::Int(n) if (lo..=hi).contains(n) => Ok(*n),
        _ => Err(messages::json_expected_int(field, lo, hi)),
    }
}

pub(crate) fn json_text(v: &Json, field: &str) -> Result<Latin1, Problem> {
    match v {
        Json::Str(s) => Ok(Latin1(s.clone())),
        _ => Err(messages::json_expected_string(field)),
    }
}

pub(crate) fn json_list<'j>(v: &'j Json, fixed: Option<usize>, field: &str) -> Result<&'j [Json], Problem> {
    match v {
        Json::Array(items) => match fixed {
            Some(n) if items.len() != n => Err(messages::model_size_rule(field, items.len() as u64, n as u64)),
            _ => Ok(items),
        },
        _ => Err(messages::json_expected_list(field)),
    }
}

fn hex_token(v: &Json, digits: usize) -> Option<u128> {
    match v {
        Json::Str(s) if s.len() == digits && s.iter().all(|&c| c.is_ascii_digit() || (b'a'..=b'f').contains(&c)) => {
            u128::from_str_radix(std::str::from_utf8(s).ok()?, 16).ok()
        }
        _ => None,
    }
}

pub(crate) fn json_float_in(v: &Json, enc: Encoding, field: &str) -> Result<Float, Problem> {
    let hex_problem = |digits: u64| messages::json_expected_hex(field, digits, encoding_name(enc));
    Ok(match enc {
        Encoding::IeeeSingle => Float::IeeeSingle(hex_token(v, 8).ok_or_else(|| hex_problem(8))? as u32),
        Encoding::IeeeDouble => Float::IeeeDouble(hex_token(v, 16).ok_or_else(|| hex_problem(16))? as u64),
        Encoding::M68kExtended => {
            let bits = hex_token(v, 24).ok_or_else(|| hex_problem(24))?;
            Float::IeeeExtended { high: (bits >> 64) as u32, mantissa: bits as u64 }
        }
        Encoding::CharString => match v {
            Json::Str(s) => Float::CharString(Box::new(Latin1(s.clone()))),
            _ => return Err(messages::json_expected_charstring(field)),
        },
        Encoding::UInt8 => Float::UInt8(json_int(v, 0, 0xFF, field)? as u8),
        Encoding::UInt16 => Float::UInt16(json_int(v, 0, 0xFFFF, field)? as u16),
        Encoding::UInt32 => Float::UInt32(json_int(v, 0, 0xFFFF_FFFF, field)? as u32),
    })
}

pub(crate) fn json_floats(v: &Json, enc: Encoding, fixed: Option<usize>, field: &str) -> Result<Vec<Float>, Problem> {
    json_list(v, fixed, field)?.iter().map(|x| json_float_in(x, enc, field)).collect()
}

// ------------------------------------------------------------------ PREF lines (R12, R31)

fn trim_blanks(s: &[u8]) -> &[u8] {
    let start = s.iter().position(|&b| b != b' ' && b != b'\t').unwrap_or(s.len());
    let end = s.iter().rposition(|&b| b != b' ' && b != b'\t').map_or(start, |p| p + 1);
    s.get(start..end).unwrap_or(&[])
}

/// The value (ASCII upper-cased, blanks trimmed) and line offset of the last
/// line setting `name`, matched ASCII-case-insensitively (R12, R31); None when no line does.
pub(crate) fn pref_lookup(text: &Latin1, name: &str) -> Option<(Vec<u8>, usize)> {
    let mut found = None;
    let mut start = 0;
    for line in text.0.split(|&b| b == b'\n') {
        if let Some(eq) = line.iter().position(|&b| b == b'=') {
            let (key, value) = (line.get(..eq).unwrap_or(&[]), line.get(eq + 1..).unwrap_or(&[]));
            if trim_blanks(key).eq_ignore_ascii_case(name.as_bytes()) {
                found = Some((trim_blanks(value).to_ascii_uppercase(), start));
            }
        }
        start += line.len() + 1;
    }
    found
}

/// A PREF value as messages quote it (R31): bytes outside 0x20..0x7E as
/// `\xNN`, cut after 32 bytes with "...".
pub(crate) fn show_value(value: &[u8]) -> String {
    let mut out = String::new();
    for &c in value.iter().take(32) {
        if (0x20..=0x7E).contains(&c) {
            out.push(char::from(c));
        } else {
            out.push_str(&format!("\\x{c:02x}"));
        }
    }
    if value.len() > 32 {
        out.push_str("...");
    }
    out
}

// ------------------------------------------------------------------ streaming I/O

/// The bytes `[base, base + buf.len())` of a source, in a buffer that grows
/// only as far as the largest record or chunk without records needs.
pub(crate) struct Window {
    pub buf: Vec<u8>,
    pub base: u64,
}

impl Window {
    pub(crate) fn new() -> Self {
        Window { buf: Vec::new(), base: 0 }
    }

    /// How many bytes from file offset `at` are held.
    pub(crate) fn held(&self, at: u64) -> usize {
        if at < self.base || at - self.base > self.buf.len() as u64 {
            return 0;
        }
        self.buf.len() - (at - self.base) as usize
    }

    /// Make the window start at `at` and hold (at least) n bytes of `src`.
    pub(crate) fn load<R: Read + Seek>(&mut self, src: &mut R, at: u64, n: usize) -> Result<(), Error> {
        let keep = self.held(at);
        if keep > 0 {
            let from = self.buf.len() - keep;
            self.buf.copy_within(from.., 0);
            self.buf.truncate(keep);
        } else {
            self.buf.clear();
        }
        self.base = at;
        if keep >= n {
            return Ok(());
        }
        self.buf.resize(n, 0);
        let start = at + keep as u64;
        let read = match self.buf.get_mut(keep..) {
            Some(dst) => src.seek(SeekFrom::Start(start)).and_then(|_| src.read_exact(dst)),
            None => Ok(()),
        };
        read.or_else(|_| {
            self.buf.truncate(keep);
            messages::source_failed(start as usize, "/container")
        })
    }
}

static SPOOLS: AtomicUsize = AtomicUsize::new(0);

/// A temporary copy of a stream that cannot seek (a pipe), so that the
/// chunk walk (R27) can come back; the file is removed when it is dropped.
pub struct Spool {
    file: File,
    path: PathBuf,
}

impl Spool {
    /// Copy all of `input` into a new file in the temporary directory.
    pub fn new<I: Read>(input: &mut I) -> io::Result<Spool> {
        let mut attempt = 0;
        loop {
            let n = SPOOLS.fetch_add(1, Ordering::Relaxed);
            let path = std::env::temp_dir().join(format!("ob3d-spool-{}-{n}", std::process::id()));
            match OpenOptions::new().read(true).write(true).create_new(true).open(&path) {
                Ok(mut file) => {
                    let mut spool_guard = Spool { file: file.try_clone()?, path };
                    io::copy(input, &mut file)?;
                    spool_guard.file.seek(SeekFrom::Start(0))?;
                    return Ok(spool_guard);
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists && attempt < 100 => attempt += 1,
                Err(e) => return Err(e),
            }
        }
    }
}

impl Read for Spool {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        self.file.read(buf)
    }
}

impl Seek for Spool {
    fn seek(&mut self, pos: SeekFrom) -> io::Result<u64> {
        self.file.seek(pos)
    }
}

impl Drop for Spool {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}
