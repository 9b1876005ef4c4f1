// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/ts/runtime/validate.ts.
// validate(doc): the meaning-level findings of a decoded document, by the
// algorithm every codec shares (docs/validate.md), over the tables the
// generator writes into validation.ts.  Nothing here knows a chunk or tag.
//
// The order: each chunk's presence and repetition rules; then every record's
// tags in file order (tag lists, order rules, keyframe times), collecting the
// index values; then the indices; then the loops of links into the records'
// own chunk; all sorted by byte offset, stably.

import { CharString, shownValue } from "./runtime.js";

const SLOT = /\{([a-z]+)\}/g;

/** A catalog text with each `{name}` given replaced. */
export function fill(text: string, names: Readonly<Record<string, string | number>>): string {
  return text.replace(SLOT, (whole, name: string) => (name in names ? String(names[name]) : whole));
}

/** A field whose values index records (R22). */
export interface Site {
  what: string; // "tag field" or "chunk field"
  target: string | null; // the chunk it indexes; null: the one it stands in
  key: string | null; // the target records' field it must equal, or null: a record index
  reserved: ReadonlySet<number>; // values its enum names, needing no record (R30)
  array: boolean;
}

/** A chunk's point-count rule (R23): its `count` array holds minimum + n*step. */
export interface Points {
  what: string;
  count: readonly [string, string]; // (property, JSON name) of the counted array
  basisTag: string;
  basis: string; // the property of the basis tag's field
  target: string; // the chunk whose records give the step
  key: string; // (properties of) their basis number
  step: string; // and step
  minimum: number;
  steps: ReadonlyMap<number, number>; // reserved bases' steps (R37)
}

/** What validation.ts generates from the schema. */
export interface Tables {
  texts: Readonly<Record<string, readonly [string, string, string]>>; // kind -> [severity, rule, text]
  forms: Readonly<Record<string, string>>; // element, chain-step, line
  sites: readonly Site[];
  counted: ReadonlyMap<string, number>; // chunk IDs whose records are counted -> the size of their count
  tagsField: ReadonlyMap<string, readonly [string, string]>; // chunk -> (property, JSON name) of its tag list
  recordSites: ReadonlyMap<string, readonly (readonly [string, string, number])[]>;
  tagSites: ReadonlyMap<string, readonly (readonly [string, string, number])[]>;
  keys: ReadonlyMap<string, readonly (readonly [string, string])[]>; // chunk -> (property, schema name)
  requires: ReadonlyMap<string, readonly string[]>;
  requiresBefore: ReadonlyMap<string, string>;
  keyframe: ReadonlyMap<string, string>; // tag -> the property of its time
  allowed: ReadonlyMap<string, ReadonlySet<string>>; // tag -> the chunks that list it
  tagsLast: ReadonlySet<string>; // chunks whose tag list is their record's last field
  points: ReadonlyMap<string, Points>;
  prefChunk: string; // the chunk whose lines set the PREF variables
  divisors: readonly (readonly [string, string])[]; // (PREF variable, the float kind it divides): positive (R38)
}

/** Whether a PREF value can divide (R38): an R8 decimal, finite and above zero. */
export function positiveDecimal(text: string): boolean {
  const value = new CharString(text).value;
  return value !== null && Number.isFinite(value) && value > 0;
}

/** One finding: its severity, rule, the offset and OB3D-JSON path of what it concerns, and its words. */
export class Finding {
  constructor(
    readonly severity: string,
    readonly rule: string,
    readonly offset: number,
    readonly path: string,
    readonly message: string,
    private readonly lineForm: string,
  ) {}

  /** Its line, as every codec prints it. */
  toString(): string {
    return fill(this.lineForm, { severity: this.severity, rule: this.rule, offset: this.offset, path: this.path, message: this.message });
  }
}

// An index value met on the walk.  An array's element keeps its index `k`
// (-1 for a scalar): its path and words are made only for a finding, since a
// mesh has millions of elements and few findings.
interface Value {
  site: number;
  target: string;
  value: number;
  at: readonly number[];
  path: string;
  what: string;
  k: number;
  home: readonly [string, number] | null;
}

// The walk reads model objects by the property names its tables give.
type Obj = Record<string, unknown>;
/** A document as the walk reads it. */
export type Doc = { readonly chunks: readonly Obj[] };
export type RecordSize = (chunk: string, record: unknown, settings: unknown) => number;
export type ChunkSize = (chunk: unknown, settings: unknown) => number;

function idOf(chunk: Obj): string | null {
  return "raw" in chunk ? null : (chunk.id as string);
}

export class Validator {
  private readonly found: Finding[] = [];
  private readonly values: Value[] = [];
  private readonly records = new Map<string, number>(); // a chunk ID's record count, over all its chunks (R4a)
  private readonly keyed = new Map<string, Set<number>>();
  private readonly totals = new Map<string, number>(); // every chunk ID's record count, known before the walk
  private readonly deferred: (() => void)[] = []; // index findings, added after the walk's own
  private readonly steps = new Map<string, Map<number, number>>();
  private chunkAt: number[] | null = null;
  // where each record of a counted chunk starts, made once for a chunk when a finding first
  // needs it: summing the records before each finding was quadratic in findings
  private readonly recordAt = new Map<number, number[]>();

  constructor(
    private readonly t: Tables,
    private readonly doc: Doc,
    private readonly recordSize: RecordSize,
    private readonly chunkSize: ChunkSize,
    private readonly settings: unknown,
  ) {}

  // ---------------------------------------------------------------- offsets
  private offset(at: readonly number[]): number {
    if (this.chunkAt === null) {
      this.chunkAt = [];
      let pos = 12;
      for (const chunk of this.doc.chunks) {
        this.chunkAt.push(pos);
        const size = "raw" in chunk ? (chunk.raw as Uint8Array).length : this.chunkSize(chunk, this.settings);
        pos += 8 + size + (size & 1);
      }
    }
    const chunk = this.doc.chunks[at[0]!]!;
    let pos = this.chunkAt[at[0]!]!;
    if (at.length === 1) return pos;
    const name = chunk.id as string;
    if (at[1]! < 0) {
      // a tag of a single chunk
      const attr = this.t.tagsField.get(name)![0];
      if (!this.t.tagsLast.has(name)) return pos;
      const cut = { ...chunk, [attr]: (chunk[attr] as unknown[]).slice(0, at[2]) };
      return pos + 8 + this.chunkSize(cut, this.settings);
    }
    const records = chunk.records as Obj[];
    let starts = this.recordAt.get(at[0]!);
    if (starts === undefined) {
      starts = [pos + 8 + this.t.counted.get(name)!]; // past the chunk header and its record count
      for (let r = 0; r + 1 < records.length; r++) {
        starts.push(starts[r]! + this.recordSize(name, records[r]!, this.settings));
      }
      this.recordAt.set(at[0]!, starts);
    }
    pos = starts[at[1]!]!;
    if (at.length === 2 || !this.t.tagsLast.has(name)) return pos;
    const record = records[at[1]!]!;
    const attr = this.t.tagsField.get(name)![0];
    const cut = { ...record, [attr]: (record[attr] as unknown[]).slice(0, at[2]) };
    return pos + this.recordSize(name, cut, this.settings);
  }

  private add(kind: string, at: readonly number[], path: string, names: Readonly<Record<string, string | number>>): void {
    const [severity, rule, text] = this.t.texts[kind]!;
    this.found.push(new Finding(severity, rule, this.offset(at), path, fill(text, names), this.t.forms.line!));
  }

  // ---------------------------------------------------------------- the walk
  run(): Finding[] {
    const t = this.t;
    const present = this.doc.chunks.map(idOf);
    for (const p of t.points.values()) {
      const steps = this.steps.get(p.target) ?? new Map<number, number>();
      this.steps.set(p.target, steps);
      for (const chunk of this.doc.chunks) {
        if (idOf(chunk) !== p.target) continue;
        for (const record of chunk.records as Obj[]) {
          const key = record[p.key] as number;
          if (!steps.has(key)) steps.set(key, record[p.step] as number);
        }
      }
    }
    // the index checks need every chunk's record count (R4a) and every key value:
    // gathered first, so that the walk checks each value as it meets it and keeps
    // only the links the loop check follows
    this.doc.chunks.forEach((chunk) => {
      const name = idOf(chunk);
      if (name === null) return;
      const objs = t.counted.has(name) ? (chunk.records as Obj[]) : [chunk];
      if (t.counted.has(name)) this.totals.set(name, (this.totals.get(name) ?? 0) + objs.length);
      for (const [attr, key] of t.keys.get(name) ?? []) {
        const k = `${name}\u0000${key}`;
        const set = this.keyed.get(k) ?? new Set<number>();
        this.keyed.set(k, set);
        for (const obj of objs) set.add(obj[attr] as number);
      }
    });
    const seen = new Set<string>();
    present.forEach((name, ci) => {
      if (name === null) return;
      for (const need of t.requires.get(name) ?? []) {
        if (!present.includes(need)) {
          this.add("presence", [ci], `/chunks/${ci}`, { chunk: name, need, article: "AEIOU".includes(need[0] ?? "x") ? "an" : "a" });
        }
      }
      if (seen.has(name) && t.counted.has(name)) this.add("repeated", [ci], `/chunks/${ci}`, { chunk: name });
      seen.add(name);
    });
    this.divisors(present);
    this.doc.chunks.forEach((chunk, ci) => {
      const name = idOf(chunk);
      if (name === null) return;
      if (!t.counted.has(name)) {
        this.record(name, ci, -1, chunk, `/chunks/${ci}`, null);
        return;
      }
      const base = this.records.get(name) ?? 0;
      const records = chunk.records as Obj[];
      records.forEach((record, ri) => {
        this.record(name, ci, ri, record, `/chunks/${ci}/records/${ri}`, [name, base + ri]);
      });
      this.records.set(name, base + records.length);
    });
    for (const report of this.deferred) report();
    this.cycles();
    return this.found.sort((a, b) => a.offset - b.offset);
  }

  private record(chunk: string, ci: number, ri: number, obj: Obj, path: string, home: readonly [string, number] | null): void {
    const t = this.t;
    const at = ri >= 0 ? [ci, ri] : [ci];
    for (const [attr, fname, site] of t.recordSites.get(chunk) ?? []) this.collect(chunk, site, obj[attr], at, `${path}/${fname}`, home);
    const field = t.tagsField.get(chunk);
    if (field === undefined) return;
    const [attr, fname] = field;
    const before = new Set<string>();
    let time: number | null = null;
    (obj[attr] as Obj[]).forEach((tag, ti) => {
      const name = tag.tag as string;
      const tpath = `${path}/${fname}/${ti}`;
      const tat = [ci, ri, ti];
      if (!t.allowed.get(name)!.has(chunk)) this.add("tag-list", tat, tpath, { tag: name, chunk });
      const need = t.requiresBefore.get(name);
      if (need !== undefined && !before.has(need)) this.add("order", tat, tpath, { tag: name, before: need });
      before.add(name);
      for (const [tattr, tname, site] of t.tagSites.get(name) ?? []) this.collect(chunk, site, tag[tattr], tat, `${tpath}/${tname}`, home);
      const timed = t.keyframe.get(name);
      if (timed !== undefined) {
        const now = (tag[timed] as { value: number | null }).value;
        if (now === null || Number.isNaN(now)) {
          this.add("time-not-number", tat, tpath, { tag: name });
          return;
        }
        if (time !== null && now < time) this.add("time-backwards", tat, tpath, { tag: name });
        time = now;
      }
    });
    const rule = t.points.get(chunk);
    if (rule !== undefined) this.points(rule, obj, obj[attr] as Obj[], at, path);
  }

  /** R38: a divisor the PREF chunk writes (TIMEBASE, ATTBASE) is a positive number. */
  private divisors(present: readonly (string | null)[]): void {
    const ci = present.indexOf(this.t.prefChunk); // a second PREF chunk does not decode
    if (ci < 0) return;
    const written = (this.settings as { values: ReadonlyMap<string, string> }).values;
    for (const [variable, kind] of this.t.divisors) {
      const value = written.get(variable);
      if (value !== undefined && !positiveDecimal(value)) {
        this.add("divisor", [ci], `/chunks/${ci}`, { variable, value: shownValue(value), floatkind: kind });
      }
    }
  }

  /** R23: a cubic spline (a record with a basis tag) holds minimum + n*step points. */
  private points(p: Points, obj: Obj, tags: readonly Obj[], at: readonly number[], path: string): void {
    const basis = tags.find((tag) => tag.tag === p.basisTag);
    if (basis === undefined) return;
    const number = basis[p.basis] as number;
    const step = this.steps.get(p.target)?.get(number) ?? p.steps.get(number);
    if (step === undefined) return; // a basis nothing defines: its index finding says so
    const n = (obj[p.count[0]] as unknown[]).length;
    if (n >= p.minimum && (step === 0 ? n === p.minimum : (n - p.minimum) % step === 0)) return;
    this.add("spline-points", at, `${path}/${p.count[1]}`, { what: p.what, count: n, basis: number, minimum: p.minimum, step });
  }

  private collect(chunk: string, index: number, v: unknown, at: readonly number[], path: string, home: readonly [string, number] | null): void {
    const site = this.t.sites[index]!;
    const target = site.target ?? chunk;
    if (!site.array) {
      const one: Value = { site: index, target, value: v as number, at, path, what: site.what, k: -1, home };
      this.check(one);
      // a one-value link from a record into its own chunk: the loop check follows it
      if (home !== null && site.key === null && home[0] === target) this.values.push(one);
      return;
    }
    const values = v as number[];
    for (let k = 0; k < values.length; k++) {
      const x = values[k]!;
      if (!this.holds(site, target, x)) this.check({ site: index, target, value: x, at, path, what: site.what, k, home });
    }
  }

  /** Whether an index value names a record (or a key, or a reserved value) of its chunk. */
  private holds(site: Site, target: string, value: number): boolean {
    if (site.key === null) return value >= 0 && value < (this.totals.get(target) ?? 0);
    return this.keyed.get(`${target}\u0000${site.key}`)?.has(value) === true || site.reserved.has(value);
  }

  /** R22: a value that names no record is a finding, reported after the walk's own. */
  private check(v: Value): void {
    const site = this.t.sites[v.site]!;
    if (this.holds(site, v.target, v.value)) return;
    this.deferred.push(() => {
      if (site.key === null) {
        const n = this.totals.get(v.target) ?? 0;
        const kind = !this.totals.has(v.target) ? "index-absent" : n === 1 ? "index-one" : "index-many";
        this.add(kind, v.at, this.pathOf(v), { what: this.whatOf(v), value: v.value, chunk: v.target, count: n });
      } else {
        this.add("keyed", v.at, this.pathOf(v), { what: this.whatOf(v), value: v.value, chunk: v.target, key: site.key });
      }
    });
  }

  private pathOf(v: Value): string {
    return v.k < 0 ? v.path : `${v.path}/${v.k}`;
  }

  private whatOf(v: Value): string {
    return v.k < 0 ? v.what : fill(this.t.forms.element!, { what: v.what, k: v.k });
  }

  // ---------------------------------------------------------------- after the walk
  /** A chain of one-value links from records back into their own chunk must end. */
  private cycles(): void {
    const edges = new Map<string, { chunk: string; what: string; step: Map<number, Value> }>();
    for (const v of this.values) {
      const k = `${v.target}\u0000${v.what}`;
      const edge = edges.get(k) ?? { chunk: v.target, what: v.what, step: new Map<number, Value>() };
      edges.set(k, edge);
      const home = v.home!; // only links with a home are kept
      if (!edge.step.has(home[1])) edge.step.set(home[1], v);
    }
    for (const { chunk, what, step } of edges.values()) {
      const done = new Set<number>(); // every record a walk has passed: its chain is known
      for (const start of [...step.keys()].sort((a, b) => a - b)) {
        const path: number[] = [];
        const onPath = new Set<number>();
        let node = start;
        while (step.has(node) && !onPath.has(node) && !done.has(node)) {
          path.push(node);
          onPath.add(node);
          node = step.get(node)!.value;
        }
        if (onPath.has(node)) {
          const loop = path.slice(path.indexOf(node));
          const first = step.get(loop[0]!)!;
          const chain = [...loop, loop[0]!].join(this.t.forms["chain-step"]!);
          this.add("cycle", first.at, first.path, { what, chunk, chain });
        }
        for (const n of path) done.add(n);
      }
    }
  }
}
