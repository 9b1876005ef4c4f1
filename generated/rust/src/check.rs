// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/rust/runtime/check.rs.
//! The validation runtime: the algorithm every codec's `validate()` shares
//! (docs/validate.md), over tables and a walker the generator writes into
//! validate.rs. Nothing here knows a chunk or a tag.
//!
//! Findings are sorted by (offset, phase, order made), which is the stable
//! sort by offset of the phases one after another: chunk rules, each record's
//! tags in file order, the indices, the loops. Index values are checked as
//! they are met (every record count is known before the walk), and only the
//! links that can make a loop are kept.

use std::collections::HashMap;
use std::fmt;

use crate::runtime::{is_decimal, pref_lookup, show_value, Latin1};

// The kinds of finding, in the order of the catalog's texts.
pub(crate) const PRESENCE: usize = 0;
pub(crate) const REPEATED: usize = 1;
pub(crate) const TAG_LIST: usize = 2;
pub(crate) const ORDER: usize = 3;
pub(crate) const TIME_NOT_NUMBER: usize = 4;
pub(crate) const TIME_BACKWARDS: usize = 5;
pub(crate) const SPLINE_POINTS: usize = 6;
pub(crate) const INDEX_ABSENT: usize = 7;
pub(crate) const INDEX_ONE: usize = 8;
pub(crate) const INDEX_MANY: usize = 9;
pub(crate) const KEYED: usize = 10;
pub(crate) const CYCLE: usize = 11;
pub(crate) const DIVISOR: usize = 12;

/// One meaning-level finding (docs/validate.md): a rule a file breaks and
/// still decodes, such as an index past its chunk's records (R22).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Finding {
    /// "error" or "warning".
    pub severity: &'static str,
    /// An erratum id and a short name: "R22 index".
    pub rule: &'static str,
    /// The byte offset of the tag, record or chunk it concerns.
    pub offset: u64,
    /// Its OB3D-JSON pointer: "/chunks/3/records/0/tags/1/parent".
    pub path: String,
    /// One line of text.
    pub message: String,
    line: &'static str,
}

impl fmt::Display for Finding {
    /// The finding's line, as every codec prints it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let offset = self.offset.to_string();
        let names = [
            ("severity", self.severity),
            ("rule", self.rule),
            ("offset", offset.as_str()),
            ("path", self.path.as_str()),
            ("message", self.message.as_str()),
        ];
        f.write_str(&fill(self.line, &names))
    }
}

/// A field whose values index records (R22).
pub(crate) struct Site {
    pub what: &'static str,
    pub field: &'static str,
    pub target: Option<usize>,
    pub key: Option<usize>,
    pub key_name: &'static str,
    pub reserved: &'static [u64],
}

/// A chunk's point-count rule (R23): its counted array holds minimum + n*step.
pub(crate) struct Points {
    pub what: &'static str,
    pub field: &'static str,
    pub minimum: u64,
    /// The reserved bases' (number, step) pairs (R37).
    pub steps: &'static [(u64, u64)],
}

pub(crate) struct Tables {
    pub texts: &'static [[&'static str; 3]],
    pub element: &'static str,
    pub chain_step: &'static str,
    pub line: &'static str,
    pub sites: &'static [Site],
    pub chunk_names: &'static [&'static str],
    pub counted: &'static [bool],
    pub count_size: &'static [u64],
    pub tags_last: &'static [bool],
    pub tags_field: &'static [&'static str],
    pub requires: &'static [&'static [usize]],
    pub tag_names: &'static [&'static str],
    pub allowed: &'static [u64],
    pub requires_before: &'static [Option<usize>],
    pub key_count: usize,
    pub points: &'static [Points],
    /// (PREF variable, the float kind it divides): each must be a positive number (R38).
    pub divisors: &'static [(&'static str, &'static str)],
}

/// Whether a PREF value can divide (R38): an R8 decimal, finite and above zero.
pub(crate) fn positive_decimal(value: &[u8]) -> bool {
    let parsed = std::str::from_utf8(value).ok().filter(|_| is_decimal(value)).and_then(|s| s.parse::<f64>().ok());
    parsed.is_some_and(|x| x.is_finite() && x > 0.0)
}

/// What the walker tells the runtime of a document's shape, for counts and offsets.
pub(crate) trait Shape {
    fn record_count(&self, ci: usize) -> u64;
    /// The content size of chunk `ci` (`ri` None, `cut` None); of a single
    /// chunk with its first `cut` tags (`ri` None); of its record `ri` with its
    /// first `cut` tags (None: all of them).
    fn size(&self, ci: usize, ri: Option<usize>, cut: Option<usize>) -> u64;
}

/// A catalog text with each `{name}` of `names` replaced by its value.
pub(crate) fn fill(text: &str, names: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after
            .find('}')
            .and_then(|close| names.iter().find(|(n, _)| *n == &after[..close]).map(|hit| (close, hit)))
        {
            Some((close, (_, value))) => {
                out.push_str(value);
                rest = &after[close + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

struct Made {
    offset: u64,
    phase: u8,
    seq: usize,
    finding: Finding,
}

struct Link {
    group: usize,
    home: u64,
    value: u64,
    seq: usize,
    ci: usize,
    ri: usize,
    ti: Option<usize>,
    site: usize,
}

pub(crate) struct Checker<'a> {
    t: &'static Tables,
    shape: &'a dyn Shape,
    kinds: Vec<Option<usize>>,
    total: Vec<u64>,
    present: Vec<bool>,
    base: Vec<u64>,
    keys: Vec<Vec<u64>>,
    steps: Vec<HashMap<u64, u64>>,
    found: Vec<Made>,
    seq: usize,
    links: Vec<Link>,
    groups: HashMap<(usize, usize), usize>,
    chunk_at: Option<Vec<u64>>,
    record_at: HashMap<usize, Vec<u64>>,
    seen: Vec<u32>,
    record_number: u32,
    ci: usize,
    ri: Option<usize>,
    time: Option<f64>,
}

impl<'a> Checker<'a> {
    pub fn new(t: &'static Tables, shape: &'a dyn Shape, kinds: Vec<Option<usize>>) -> Checker<'a> {
        let mut total = vec![0u64; t.chunk_names.len()];
        let mut present = vec![false; t.chunk_names.len()];
        let mut base = vec![0u64; kinds.len()];
        for (ci, kind) in kinds.iter().enumerate() {
            if let Some(c) = *kind {
                if t.counted[c] {
                    base[ci] = total[c];
                    total[c] += shape.record_count(ci);
                    present[c] = true;
                }
            }
        }
        Checker {
            t,
            shape,
            kinds,
            total,
            present,
            base,
            keys: vec![Vec::new(); t.key_count],
            steps: vec![HashMap::new(); t.points.len()],
            found: Vec::new(),
            seq: 0,
            links: Vec::new(),
            groups: HashMap::new(),
            chunk_at: None,
            record_at: HashMap::new(),
            seen: vec![0; t.tag_names.len()],
            record_number: 0,
            ci: 0,
            ri: None,
            time: None,
        }
    }

    /// A key field's value in a record of its chunk, before the walk.
    pub fn key(&mut self, key: usize, value: u64) {
        self.keys[key].push(value);
    }

    /// A basis record's number and step for point rule `rule`, before the walk (the first of a number counts).
    pub fn step(&mut self, rule: usize, number: u64, step: u64) {
        self.steps[rule].entry(number).or_insert(step);
    }

    /// The end of a record of a chunk with point rule `rule`: its array's count, and its basis tag's number.
    pub fn points(&mut self, rule: usize, count: u64, basis: Option<u64>) {
        let p = &self.t.points[rule];
        let Some(basis) = basis else { return }; // not a cubic spline
        let reserved = p.steps.iter().find(|(n, _)| *n == basis).map(|(_, s)| *s);
        let Some(step) = self.steps[rule].get(&basis).copied().or(reserved) else { return };
        if count >= p.minimum && if step == 0 { count == p.minimum } else { (count - p.minimum) % step == 0 } {
            return;
        }
        let path = format!("{}/{}", self.record_path(self.ci, self.ri), p.field);
        let (n, b, m, st) = (count.to_string(), basis.to_string(), p.minimum.to_string(), step.to_string());
        let names = [
            ("what", p.what),
            ("count", n.as_str()),
            ("basis", b.as_str()),
            ("minimum", m.as_str()),
            ("step", st.as_str()),
        ];
        let (ci, ri) = (self.ci, self.ri);
        self.add(2, SPLINE_POINTS, ci, ri, None, path, &names);
    }

    fn place(&mut self, ci: usize, ri: Option<usize>, ti: Option<usize>) -> u64 {
        if self.chunk_at.is_none() {
            let mut pos = 12u64;
            let mut at = Vec::with_capacity(self.kinds.len());
            for k in 0..self.kinds.len() {
                at.push(pos);
                let size = self.shape.size(k, None, None);
                pos += 8 + size + (size & 1);
            }
            self.chunk_at = Some(at);
        }
        let pos = self.chunk_at.as_ref().map_or(0, |at| at[ci]);
        let c = match self.kinds[ci] {
            Some(c) => c,
            None => return pos,
        };
        let ri = match ri {
            Some(ri) => ri,
            None => {
                return match ti {
                    Some(ti) if self.t.tags_last[c] => pos + 8 + self.shape.size(ci, None, Some(ti)),
                    _ => pos,
                }
            }
        };
        if !self.record_at.contains_key(&ci) {
            let n = self.shape.record_count(ci) as usize;
            let mut at = pos + 8 + self.t.count_size[c];
            let mut starts = Vec::with_capacity(n);
            for r in 0..n {
                starts.push(at);
                at += self.shape.size(ci, Some(r), None);
            }
            self.record_at.insert(ci, starts);
        }
        let start = self.record_at[&ci][ri];
        match ti {
            Some(ti) if self.t.tags_last[c] => start + self.shape.size(ci, Some(ri), Some(ti)),
            _ => start,
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn add(
        &mut self,
        phase: u8,
        kind: usize,
        ci: usize,
        ri: Option<usize>,
        ti: Option<usize>,
        path: String,
        names: &[(&str, &str)],
    ) {
        let offset = self.place(ci, ri, ti);
        let [severity, rule, text] = self.t.texts[kind];
        let finding = Finding { severity, rule, offset, path, message: fill(text, names), line: self.t.line };
        self.found.push(Made { offset, phase, seq: self.seq, finding });
        self.seq += 1;
    }

    fn record_path(&self, ci: usize, ri: Option<usize>) -> String {
        match ri {
            Some(ri) => format!("/chunks/{ci}/records/{ri}"),
            None => format!("/chunks/{ci}"),
        }
    }

    fn tag_path(&self, ci: usize, ri: Option<usize>, ti: usize) -> String {
        let c = self.kinds[ci].unwrap_or(0);
        format!("{}/{}/{ti}", self.record_path(ci, ri), self.t.tags_field[c])
    }

    pub fn chunk_rules(&mut self) {
        for k in self.keys.iter_mut() {
            k.sort_unstable();
        }
        let mut seen = vec![false; self.t.chunk_names.len()];
        for ci in 0..self.kinds.len() {
            let c = match self.kinds[ci] {
                Some(c) => c,
                None => continue,
            };
            let path = self.record_path(ci, None);
            for &need in self.t.requires[c] {
                if !self.present[need] {
                    let n = self.t.chunk_names[need];
                    let article = if n.starts_with(['A', 'E', 'I', 'O', 'U']) { "an" } else { "a" };
                    let names = [("chunk", self.t.chunk_names[c]), ("article", article), ("need", n)];
                    self.add(1, PRESENCE, ci, None, None, path.clone(), &names);
                }
            }
            if seen[c] && self.t.counted[c] {
                self.add(1, REPEATED, ci, None, None, path.clone(), &[("chunk", self.t.chunk_names[c])]);
            }
            seen[c] = true;
        }
    }

    /// R38: a divisor the PREF chunk `ci` writes (TIMEBASE, ATTBASE) is a positive number.
    pub fn divisors(&mut self, ci: usize, prefs: &Latin1) {
        for &(variable, kind) in self.t.divisors {
            let Some((value, _)) = pref_lookup(prefs, variable) else { continue };
            if positive_decimal(&value) {
                continue;
            }
            let shown = show_value(&value);
            let path = self.record_path(ci, None);
            self.add(
                1,
                DIVISOR,
                ci,
                None,
                None,
                path,
                &[("variable", variable), ("value", shown.as_str()), ("floatkind", kind)],
            );
        }
    }

    /// A record (`ri` Some) or a single chunk begins.
    pub fn record(&mut self, ci: usize, ri: Option<usize>) {
        self.ci = ci;
        self.ri = ri;
        self.record_number += 1;
        self.time = None;
    }

    pub fn tag(&mut self, ti: usize, tag: usize) {
        let c = self.kinds[self.ci].unwrap_or(0);
        let path = self.tag_path(self.ci, self.ri, ti);
        let (ci, ri) = (self.ci, self.ri);
        if (self.t.allowed[tag] >> c) & 1 == 0 {
            let names = [("tag", self.t.tag_names[tag]), ("chunk", self.t.chunk_names[c])];
            self.add(2, TAG_LIST, ci, ri, Some(ti), path.clone(), &names);
        }
        if let Some(before) = self.t.requires_before[tag] {
            if self.seen[before] != self.record_number {
                let names = [("tag", self.t.tag_names[tag]), ("before", self.t.tag_names[before])];
                self.add(2, ORDER, ci, ri, Some(ti), path, &names);
            }
        }
        self.seen[tag] = self.record_number;
    }

    pub fn time(&mut self, ti: usize, tag: usize, value: f64) {
        let path = self.tag_path(self.ci, self.ri, ti);
        let names = [("tag", self.t.tag_names[tag])];
        let (ci, ri) = (self.ci, self.ri);
        if value.is_nan() {
            self.add(2, TIME_NOT_NUMBER, ci, ri, Some(ti), path, &names);
            return;
        }
        if matches!(self.time, Some(before) if value < before) {
            self.add(2, TIME_BACKWARDS, ci, ri, Some(ti), path, &names);
        }
        self.time = Some(value);
    }

    /// A value of `site` in the current record (`ti` None) or tag; `k` None for a scalar.
    pub fn value(&mut self, site: usize, ti: Option<usize>, k: Option<usize>, value: u64) {
        let s = &self.t.sites[site];
        let c = self.kinds[self.ci].unwrap_or(0);
        let target = s.target.unwrap_or(c);
        let head = match ti {
            Some(ti) => self.tag_path(self.ci, self.ri, ti),
            None => self.record_path(self.ci, self.ri),
        };
        let mut path = format!("{head}/{}", s.field);
        let what = match k {
            Some(k) => {
                path.push_str(&format!("/{k}"));
                fill(self.t.element, &[("what", s.what), ("k", &k.to_string())])
            }
            None => s.what.to_string(),
        };
        let n = self.total[target];
        let kind = match s.key {
            None if value >= n => Some(if !self.present[target] {
                INDEX_ABSENT
            } else if n == 1 {
                INDEX_ONE
            } else {
                INDEX_MANY
            }),
            Some(key) if self.keys[key].binary_search(&value).is_err() && !s.reserved.contains(&value) => Some(KEYED),
            _ => None,
        };
        if let Some(kind) = kind {
            let (number, count) = (value.to_string(), n.to_string());
            let names = [
                ("what", what.as_str()),
                ("value", number.as_str()),
                ("chunk", self.t.chunk_names[target]),
                ("count", count.as_str()),
                ("key", s.key_name),
            ];
            let (ci, ri) = (self.ci, self.ri);
            self.add(3, kind, ci, ri, ti, path, &names);
        }
        // a one-value link into the records' own chunk: a step of a chain that must end
        if let (None, None, Some(ri)) = (k, s.key, self.ri) {
            if target == c {
                let next = self.groups.len();
                let group = *self.groups.entry((target, site)).or_insert(next);
                let home = self.base[self.ci] + ri as u64;
                self.links.push(Link { group, home, value, seq: self.seq, ci: self.ci, ri, ti, site });
                self.seq += 1;
            }
        }
    }

    fn cycles(&mut self) {
        let mut links = std::mem::take(&mut self.links);
        links.sort_by_key(|l| (l.group, l.home, l.seq));
        links.dedup_by(|b, a| a.group == b.group && a.home == b.home); // a record's first link is its step
        let mut start = 0;
        while start < links.len() {
            let mut end = start;
            while end < links.len() && links[end].group == links[start].group {
                end += 1;
            }
            let g = &links[start..end];
            let step = |home: u64| g.binary_search_by_key(&home, |l| l.home).ok();
            let mut mark = vec![0u8; g.len()]; // 0 not met, 1 on this walk, 2 met by a walk before
            for s in 0..g.len() {
                let mut path = Vec::new();
                let mut node = Some(s);
                while let Some(n) = node {
                    if mark[n] != 0 {
                        break;
                    }
                    mark[n] = 1;
                    path.push(n);
                    node = step(g[n].value);
                }
                if let Some(n) = node {
                    if mark[n] == 1 {
                        let from = path.iter().position(|&p| p == n).unwrap_or(0);
                        let mut chain: Vec<String> = path[from..].iter().map(|&p| g[p].home.to_string()).collect();
                        chain.push(g[path[from]].home.to_string());
                        let first = &g[path[from]];
                        let head = match first.ti {
                            Some(ti) => self.tag_path(first.ci, Some(first.ri), ti),
                            None => self.record_path(first.ci, Some(first.ri)),
                        };
                        let site = &self.t.sites[first.site];
                        let target = self.kinds[first.ci].unwrap_or(0);
                        let chain = chain.join(self.t.chain_step);
                        let names =
                            [("what", site.what), ("chunk", self.t.chunk_names[target]), ("chain", chain.as_str())];
                        let path_text = format!("{head}/{}", site.field);
                        self.add(4, CYCLE, first.ci, Some(first.ri), first.ti, path_text, &names);
                    }
                }
                for p in path {
                    mark[p] = 2;
                }
            }
            start = end;
        }
    }

    pub fn finish(mut self) -> Vec<Finding> {
        self.cycles();
        let mut found = std::mem::take(&mut self.found);
        found.sort_by_key(|m| (m.offset, m.phase, m.seq));
        found.into_iter().map(|m| m.finding).collect()
    }
}
