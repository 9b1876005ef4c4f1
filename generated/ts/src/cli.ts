#!/usr/bin/env node
// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/ts/runtime/cli.ts.
// ob3d-ts: the TypeScript codec's command line (docs/cli.md), the same
// contract as ob3d-c and ob3d-rs:
//
//   ob3d-ts decode FILE [--lenient]   OB3D-JSON on stdout
//   ob3d-ts encode FILE.json -o OUT   the file's bytes (OUT may be -)
//   ob3d-ts validate FILE             the meaning-level findings, a line each
//   ob3d-ts stream FILE               OB3D-JSON on stdout, decoded one record at a time
//   ob3d-ts restream IN OUT           IN through the streaming decoder and encoder into OUT
//   ob3d-ts bench FILE decode|encode|stream|restream N   time N runs; JSON on stdout
//   ob3d-ts serve                     the conformance testee protocol on stdin/stdout
//
// Errors go to stderr as one line and exit 1 for a file or document that is
// not valid; "io-error at PATH: cannot read: ..." with the system's words and
// exit 2 for a file that cannot be read or written, or a usage message.  An
// output file appears only when the command succeeds.

import * as fs from "node:fs";
import * as path from "node:path";
import {
  Ob3dError,
  SCHEMA_DIGEST,
  SCHEMA_NAME,
  SCHEMA_VERSION,
  VERSION,
  copy,
  decode,
  encode,
  fromJson,
  stream,
  streamToJson,
  toJson,
  validate,
} from "./index.js";
import type { Sink, StreamInput } from "./index.js";
import { ByteSink, joined } from "./runtime.js";

const EXIT_INVALID = 1;
const EXIT_USAGE = 2;

const USAGE = `usage: ob3d-ts decode FILE [--lenient]    OB3D-JSON of FILE on stdout; --lenient keeps unreadable chunks raw
       ob3d-ts encode FILE.json -o OUT    the file OB3D-JSON describes, written to OUT
       ob3d-ts validate FILE              the file's meaning-level findings, a line each (exit 1 on an error)
       ob3d-ts stream FILE                as decode, one record at a time, in bounded memory
       ob3d-ts restream IN OUT            IN through the streaming decoder and encoder into OUT
       ob3d-ts bench FILE decode|encode|stream|restream N   time N runs; JSON on stdout
       ob3d-ts serve                      the conformance testee protocol on stdin/stdout
       ob3d-ts --help | --version
FILE, IN and OUT may be - for standard input or output.
Exit status: 0 done, 1 an invalid file or document, 2 a usage or I/O error.
`;

// The C library's strerror words, which the other programs print (R32):
// Node gives libuv's, which differ in case and sometimes in words.
const STRERROR: Record<string, string> = {
  ENOENT: "No such file or directory",
  EISDIR: "Is a directory",
  ENOTDIR: "Not a directory",
  EACCES: "Permission denied",
  EPERM: "Operation not permitted",
  ENOSPC: "No space left on device",
  EROFS: "Read-only file system",
  EEXIST: "File exists",
  ENAMETOOLONG: "File name too long",
  ELOOP: "Too many levels of symbolic links",
  EMFILE: "Too many open files",
  EIO: "Input/output error",
  EBADF: "Bad file descriptor",
  EPIPE: "Broken pipe",
  EFBIG: "File too large",
  EDQUOT: "Disk quota exceeded",
  ENXIO: "No such device or address",
  EINVAL: "Invalid argument",
  ENOMEM: "Cannot allocate memory",
};

class IoFailure extends Error {
  constructor(
    readonly where: string,
    readonly verb: string,
    readonly code: string,
  ) {
    super(`io-error at ${where}: cannot ${verb}: ${STRERROR[code] ?? code}`);
  }
}

function ioFailure(where: string, verb: string, err: unknown): IoFailure {
  const code = (err as { code?: unknown }).code;
  return new IoFailure(where, verb, typeof code === "string" ? code : "EIO");
}

function readAll(fd: number): Uint8Array {
  const parts: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const chunk = new Uint8Array(1 << 20);
    let got: number;
    try {
      got = fs.readSync(fd, chunk, 0, chunk.length, null);
    } catch (err) {
      if ((err as { code?: string }).code === "EAGAIN") continue;
      if ((err as { code?: string }).code === "EOF") break;
      throw err;
    }
    if (got === 0) break;
    parts.push(chunk.subarray(0, got));
    total += got;
  }
  return joined(parts, total);
}

/** The file, or standard input for "-". */
function readInput(where: string): Uint8Array {
  try {
    if (where === "-") return readAll(0);
    return new Uint8Array(fs.readFileSync(where));
  } catch (err) {
    throw ioFailure(where, "read", err);
  }
}

/** A file to stream: read piece by piece where it can seek; standard input is read whole. */
function streamInput(where: string): { input: StreamInput; close: () => void } {
  if (where === "-") return { input: readInput(where), close: () => undefined };
  let fd: number;
  try {
    fd = fs.openSync(where, "r");
    const st = fs.fstatSync(fd);
    if (st.isDirectory()) {
      fs.closeSync(fd);
      throw Object.assign(new Error("directory"), { code: "EISDIR" });
    }
    const source = {
      readInto(target: Uint8Array, at: number): number {
        let got = 0;
        while (got < target.length) {
          const n = fs.readSync(fd, target, got, target.length - got, at + got);
          if (n === 0) break;
          got += n;
        }
        return got;
      },
    };
    return { input: { size: st.size, source }, close: () => fs.closeSync(fd) };
  } catch (err) {
    throw ioFailure(where, "read", err);
  }
}

/** Whether a path is opened and written through rather than replaced: a device
 * (/dev/null), a FIFO, a socket, or a file with hard links, as cp and gzip do;
 * replacing one would put a new regular file in its place. */
function writtenThrough(where: string): boolean {
  try {
    const st = fs.statSync(where);
    return !st.isFile() || st.nlink > 1;
  } catch {
    return false; // not there: made new
  }
}

/** Where a chain of symbolic links from a path ends (its last name may not exist yet). */
function linkTarget(where: string): string {
  let at = where;
  for (let hops = 0; hops < 40; hops++) {
    let next: string;
    try {
      next = fs.readlinkSync(at);
    } catch {
      break;
    }
    at = path.resolve(path.dirname(at), next);
  }
  return at;
}

/** An output that appears only if the command succeeds: a temporary file beside
 * the target, renamed over it at the end (a replaced file keeps its mode). A
 * symbolic link stays a link: the file it names is replaced. What writtenThrough
 * names is written as it is. */
class Output {
  private fd: number;
  private readonly tmp: string | null;
  private readonly target: string;
  private readonly through: boolean;
  private position = 0;

  constructor(readonly where: string) {
    this.target = where;
    this.through = where !== "-" && writtenThrough(where);
    if (where === "-" || this.through) {
      this.tmp = null;
      try {
        this.fd = where === "-" ? 1 : fs.openSync(where, "w");
      } catch (err) {
        throw ioFailure(where, "write", err);
      }
      return;
    }
    this.target = linkTarget(where);
    const dir = path.dirname(this.target);
    const base = path.basename(this.target);
    this.tmp = path.join(dir, `${base}.part.${process.pid}.${Date.now().toString(36)}`);
    let mode = 0o666;
    try {
      mode = fs.statSync(this.target).mode & 0o7777;
    } catch {
      // a new file: 0666 less the umask, as a plain write gives it
    }
    try {
      this.fd = fs.openSync(this.tmp, "wx", mode);
      if (mode !== 0o666) fs.fchmodSync(this.fd, mode);
    } catch (err) {
      throw ioFailure(where, "write", err);
    }
  }

  get seekable(): boolean {
    return this.tmp !== null;
  }

  write(data: Uint8Array): void {
    let done = 0;
    while (done < data.length) {
      try {
        done += fs.writeSync(this.fd, data, done, data.length - done, this.tmp === null ? null : this.position + done);
      } catch (err) {
        if ((err as { code?: string }).code === "EAGAIN") continue; // a pipe that is full: try again
        this.drop();
        throw ioFailure(this.where, "write", err);
      }
    }
    this.position += data.length;
  }

  writeAt(at: number, data: Uint8Array): void {
    try {
      fs.writeSync(this.fd, data, 0, data.length, at);
    } catch (err) {
      this.drop();
      throw ioFailure(this.where, "write", err);
    }
  }

  drop(): void {
    if (this.through) {
      this.close();
      return;
    }
    if (this.tmp === null) return;
    try {
      fs.closeSync(this.fd);
    } catch {
      // already closed
    }
    try {
      fs.unlinkSync(this.tmp);
    } catch {
      // already gone
    }
  }

  private close(): void {
    try {
      fs.closeSync(this.fd);
    } catch {
      // already closed
    }
  }

  finish(): void {
    if (this.through) {
      try {
        fs.closeSync(this.fd);
      } catch (err) {
        throw ioFailure(this.where, "write", err);
      }
      return;
    }
    if (this.tmp === null) return;
    try {
      fs.closeSync(this.fd);
      fs.renameSync(this.tmp, this.target);
    } catch (err) {
      this.drop();
      throw ioFailure(this.where, "write", err);
    }
  }
}

function writeStdout(text: string | Uint8Array): void {
  const data = typeof text === "string" ? Buffer.from(text, "latin1") : text;
  let done = 0;
  while (done < data.length) {
    try {
      done += fs.writeSync(1, data, done, data.length - done);
    } catch (err) {
      if ((err as { code?: string }).code !== "EAGAIN") throw ioFailure("-", "write", err);
    }
  }
}

/** Text to stdout as it grows, in pieces of 64 KiB, so that memory stays bounded
 * (as ob3d-c and ob3d-rs write it). */
function writePieces(pieces: Iterable<string>): void {
  let pending: string[] = [];
  let size = 0;
  for (const p of pieces) {
    pending.push(p);
    size += p.length;
    if (size > 65536) {
      writeStdout(pending.join(""));
      pending = [];
      size = 0;
    }
  }
  writeStdout(pending.join(""));
}

function restream(inPath: string, outPath: string): void {
  const { input, close } = streamInput(inPath);
  const out = new Output(outPath);
  const sink: Sink = out.seekable
    ? { write: (d) => out.write(d), writeAt: (at, d) => out.writeAt(at, d) }
    : { write: (d) => out.write(d) };
  try {
    copy(input, sink);
  } catch (err) {
    out.drop();
    throw err;
  } finally {
    close();
  }
  out.finish();
}

// ------------------------------------------------------------ testee protocol

function readExact(n: number): Uint8Array | null {
  const buf = new Uint8Array(n);
  let got = 0;
  while (got < n) {
    let k: number;
    try {
      k = fs.readSync(0, buf, got, n - got, null);
    } catch (err) {
      if ((err as { code?: string }).code === "EAGAIN") continue;
      if ((err as { code?: string }).code === "EOF") return null;
      throw err;
    }
    if (k === 0) return null;
    got += k;
  }
  return buf;
}

function frame(status: string, payload: Uint8Array): void {
  const head = new Uint8Array(5);
  new DataView(head.buffer).setUint32(0, payload.length + 1, true);
  head[4] = status.charCodeAt(0);
  writeStdout(head);
  writeStdout(payload);
}

const latin = (text: string): Uint8Array => Buffer.from(text, "latin1");

/** Bytes in memory that a Writer can seek back into, so its sizes are patched. */
function memorySink(): { sink: Sink; bytes: () => Uint8Array } {
  const out = new ByteSink();
  return { sink: { write: (d) => out.bytes(d), writeAt: (at, d) => out.buf.set(d, at) }, bytes: () => out.view() };
}

/** Answer one request: [status, payload]. */
function answer(op: string, body: Uint8Array): [string, Uint8Array] {
  try {
    switch (op) {
      case "D":
      case "L":
        return ["O", latin(toJson(decode(body, { strict: op === "D" })))];
      case "S":
        return ["O", latin([...streamToJson(stream(body))].join(""))];
      case "R": {
        const memory = memorySink();
        copy(body, memory.sink);
        return ["O", memory.bytes()];
      }
      case "E":
        return ["O", encode(fromJson(body))];
      case "V":
        return ["O", latin(validate(decode(body)).map((f) => `${String(f)}\n`).join(""))];
      case "Z":
        return ["S", latin("no zero-copy view in this codec")];
      default:
        return ["S", latin("unknown op")];
    }
  } catch (err) {
    if (err instanceof Ob3dError) return ["F", latin(err.message)];
    throw err;
  }
}

/** Frames of a little-endian u32 length, then an op byte and its payload. */
function serve(): number {
  for (;;) {
    const head = readExact(4);
    if (head === null) return 0;
    const len = new DataView(head.buffer).getUint32(0, true);
    if (len === 0 || len > 1 << 30) return 3;
    const body = readExact(len);
    if (body === null) return 3;
    const [status, payload] = answer(String.fromCharCode(body[0]!), body.subarray(1));
    frame(status, payload);
  }
}

// ------------------------------------------------------------ bench

/** The peak resident memory of this program (VmHWM, as ob3d-c and ob3d-rs report it).
 * Not getrusage's maxrss: Linux carries that across exec, so it would count the
 * parent's memory at the fork. */
function peakRssMib(): number {
  try {
    const line = fs.readFileSync("/proc/self/status", "latin1").match(/^VmHWM:\s*(\d+) kB/m);
    if (line) return Number(line[1]) / 1024;
  } catch {
    // not Linux
  }
  return process.resourceUsage().maxRSS / 1024;
}

function bench(file: string, op: string, repeat: number): number {
  const times: number[] = [];
  const streaming = op === "stream" || op === "restream";
  if (!["decode", "encode", "stream", "restream"].includes(op) || !Number.isInteger(repeat) || repeat < 0) return usage();
  const data = streaming ? null : readInput(file);
  const doc = op === "encode" ? decode(data!) : null;
  for (let r = 0; r <= repeat; r++) {
    const t0 = process.hrtime.bigint();
    if (op === "decode") {
      decode(data!);
    } else if (op === "encode") {
      encode(doc!);
    } else if (op === "stream") {
      const { input, close } = streamInput(file);
      try {
        for (const item of stream(input)) void item;
      } finally {
        close();
      }
    } else {
      restream(file, `${file}.copy`);
    }
    const t1 = process.hrtime.bigint();
    if (r > 0) times.push(Number(t1 - t0) / 1e9);
  }
  const bytes = data === null ? "" : `"bytes": ${data.length}, `;
  writeStdout(`{"op": "${op}", ${bytes}"times": [${times.map((t) => t.toFixed(9)).join(", ")}], "peak_rss_mib": ${peakRssMib().toFixed(2)}}\n`);
  return 0;
}

// ------------------------------------------------------------ main

function usage(): number {
  process.stderr.write(USAGE);
  return EXIT_USAGE;
}

/** Each command: its operands, and whether it takes --lenient or needs -o OUT. Options may
 * stand anywhere after the command, "--" ends them, "-" is an operand (standard input or
 * output); anything else that starts with "-" is an unknown option. The same table, rules
 * and lines are ob3d-c's and ob3d-rs's (docs/cli.md); node:util's parseArgs has rules and
 * words of its own, which the three programs would then not share. */
const COMMANDS: Record<string, { operands: number; takes: string; lenient?: boolean; out?: boolean }> = {
  decode: { operands: 1, takes: "FILE", lenient: true },
  encode: { operands: 1, takes: "FILE.json", out: true },
  validate: { operands: 1, takes: "FILE" },
  stream: { operands: 1, takes: "FILE" },
  restream: { operands: 2, takes: "IN OUT" },
  bench: { operands: 3, takes: "FILE OP N" },
  serve: { operands: 0, takes: "nothing" },
};
const BENCH_OPS = ["decode", "encode", "stream", "restream"];

class BadArgs extends Error {}

function badArgs(command: string, what: string): BadArgs {
  return new BadArgs(`ob3d-ts ${command}: ${what} (ob3d-ts --help says how)`);
}

interface Args {
  command: string;
  operands: string[];
  lenient: boolean;
  help: boolean;
  out: string | null;
  runs: number;
}

function parseArgs(argv: string[]): Args {
  const command = argv[0]!;
  const spec = Object.hasOwn(COMMANDS, command) ? COMMANDS[command] : undefined;
  if (spec === undefined) throw new BadArgs(`ob3d-ts: no command ${command} (ob3d-ts --help lists them)`);
  const a: Args = { command, operands: [], lenient: false, help: false, out: null, runs: 0 };
  let options = true;
  for (let i = 1; i < argv.length; i++) {
    const s = argv[i]!;
    if (options && s === "--") {
      options = false;
    } else if (options && s.startsWith("-") && s !== "-") {
      if (s === "--help" || s === "-h") a.help = true;
      else if (spec.lenient && s === "--lenient") a.lenient = true;
      else if (spec.out && s === "-o") {
        if (i + 1 >= argv.length) throw badArgs(command, "-o needs the file to write");
        a.out = argv[++i]!;
      } else throw badArgs(command, `unknown option ${s}`);
    } else if (a.operands.length === spec.operands) {
      throw badArgs(command, `one argument too many: ${s}`);
    } else {
      a.operands.push(s);
    }
  }
  if (a.help) return a;
  if (a.operands.length < spec.operands) throw badArgs(command, `takes ${spec.takes}`);
  if (spec.out && a.out === null) throw badArgs(command, "needs -o OUT");
  if (command === "bench") {
    const [, op, n] = a.operands as [string, string, string];
    if (!BENCH_OPS.includes(op)) throw badArgs(command, `OP is ${BENCH_OPS.slice(0, -1).join(", ")} or ${BENCH_OPS.at(-1)}, not ${op}`);
    const runs = /^[0-9]+$/.test(n) ? Number(n) : Number.NaN;
    if (!(runs >= 1 && runs <= 1_000_000)) throw badArgs(command, `N is a whole number of runs from 1 to 1000000, not ${n}`);
    a.runs = runs;
  }
  return a;
}

function main(argv: string[]): number {
  if (argv.length === 1 && (argv[0] === "--help" || argv[0] === "-h")) {
    writeStdout(USAGE);
    return 0;
  }
  if (argv.length === 1 && argv[0] === "--version") {
    writeStdout(`ob3d-ts ${VERSION} (schema ${SCHEMA_NAME} ${SCHEMA_VERSION})\nschema digest ${SCHEMA_DIGEST}\n`);
    return 0;
  }
  if (argv.length === 0) return usage();
  const a = parseArgs(argv);
  if (a.help) {
    writeStdout(USAGE);
    return 0;
  }
  const file = a.operands[0]!;
  switch (a.command) {
    case "serve":
      return serve();
    case "decode":
      writeStdout(toJson(decode(readInput(file), { strict: !a.lenient })));
      return 0;
    case "encode": {
      const data = encode(fromJson(readInput(file)));
      const out = new Output(a.out!);
      out.write(data);
      out.finish();
      return 0;
    }
    case "validate": {
      const findings = validate(decode(readInput(file)));
      writeStdout(findings.map((f) => `${String(f)}\n`).join(""));
      return findings.some((f) => f.severity === "error") ? EXIT_INVALID : 0;
    }
    case "stream": {
      const { input, close } = streamInput(file);
      try {
        writePieces(streamToJson(stream(input)));
      } finally {
        close();
      }
      return 0;
    }
    case "restream":
      restream(file, a.operands[1]!);
      return 0;
    default:
      return bench(file, a.operands[1]!, a.runs);
  }
}

function run(): number {
  try {
    return main(process.argv.slice(2));
  } catch (err) {
    if (err instanceof Ob3dError) {
      process.stderr.write(err.message + "\n");
      return EXIT_INVALID;
    }
    if (err instanceof BadArgs) {
      process.stderr.write(err.message + "\n");
      return EXIT_USAGE;
    }
    if (err instanceof IoFailure) {
      // standard output's reader went away: the program ends quietly, as Unix tools do
      if (err.where === "-" && err.verb === "write" && err.code === "EPIPE") return 0;
      process.stderr.write(err.message + "\n");
      return EXIT_USAGE;
    }
    process.stderr.write(`internal error: ${err instanceof Error ? err.message : String(err)}\n`);
    return 3;
  }
}

process.exitCode = run();
