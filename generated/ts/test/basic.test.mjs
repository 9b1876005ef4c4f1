// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// The package's own tests (node --test), on the schema's sample file: a
// record of MACR written by the generator from the schema alone.
import assert from "node:assert/strict";
import { test } from "node:test";
import * as ob3d from "../dist/index.js";

const SAMPLE = Uint8Array.from([70, 79, 82, 77, 0, 0, 0, 24, 79, 66, 51, 68, 77, 65, 67, 82, 0, 0, 0, 12, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]);

test("the sample decodes, and encodes back byte for byte", () => {
  const doc = ob3d.decode(SAMPLE);
  assert.equal(doc.chunks.length, 1);
  assert.equal(doc.chunks[0].id, "MACR");
  assert.equal(doc.chunks[0].records.length, 1);
  assert.deepEqual(ob3d.encode(doc), SAMPLE);
});

test("OB3D-JSON round-trips the sample", () => {
  const text = ob3d.toJson(ob3d.decode(SAMPLE));
  assert.ok(text.startsWith('{"format":"OB3D-JSON/1","chunks":[\n{"id":"MACR","records":[\n'));
  assert.deepEqual(ob3d.encode(ob3d.fromJson(text)), SAMPLE);
});

test("streaming gives the records whole decode gives", () => {
  const items = [...ob3d.stream(SAMPLE)];
  assert.deepEqual(items.map((item) => item.kind), ["chunk", "record"]);
  assert.equal([...ob3d.streamToJson(items)].join(""), ob3d.toJson(ob3d.decode(SAMPLE)));
});

test("a document larger than the encoder's first buffer encodes back exactly", () => {
  const doc = ob3d.decode(SAMPLE);
  const many = Math.min(5000, 4294967295);
  doc.chunks[0].records = new Array(many).fill(doc.chunks[0].records[0]);
  const bytes = ob3d.encode(doc);
  assert.ok(bytes.length >= many * 8);
  assert.equal(ob3d.toJson(ob3d.decode(bytes)), ob3d.toJson(doc));
});

test("a ReadableStream of small pieces streams as the whole bytes do", async () => {
  const pieces = [];
  for (let at = 0; at < SAMPLE.length; at += 3) pieces.push(SAMPLE.slice(at, at + 3));
  const readable = new ReadableStream({
    pull(controller) {
      const next = pieces.shift();
      if (next === undefined) controller.close();
      else controller.enqueue(next);
    },
  });
  const items = [];
  for await (const item of ob3d.streamFrom(readable)) items.push(item);
  assert.equal([...ob3d.streamToJson(items)].join(""), ob3d.toJson(ob3d.decode(SAMPLE)));
  const cut = SAMPLE.slice(0, SAMPLE.length - 1);
  await assert.rejects(async () => {
    for await (const item of ob3d.streamFrom([cut])) void item;
  }, (err) => err instanceof ob3d.Ob3dError && err.message === captured(() => ob3d.decode(cut)));
});

function captured(f) {
  try {
    f();
  } catch (err) {
    return err.message;
  }
  return "";
}

test("every truncation is one error with a category and an offset", () => {
  for (let n = 0; n < SAMPLE.length; n++) {
    const cut = SAMPLE.slice(0, n);
    assert.throws(() => ob3d.decode(cut), (err) => err instanceof ob3d.Ob3dError && err.offset !== null && ob3d.ERROR_CATEGORIES.includes(err.category));
  }
});

test("a count the chunk's bytes cannot hold is refused before anything is allocated (R28)", () => {
  const bomb = Uint8Array.from([70, 79, 82, 77, 0, 0, 0, 16, 79, 66, 51, 68, 77, 65, 67, 82, 0, 0, 0, 4, 255, 255, 255, 255]);
  assert.throws(() => ob3d.decode(bomb), (err) => err instanceof ob3d.Ob3dError && err.category === "too-large");
});

test("a document's problem names its JSON path", () => {
  assert.throws(
    () => ob3d.fromJson('{"format":"OB3D-JSON/1","chunks":[{"id":7}]}'),
    (err) => err instanceof ob3d.Ob3dError && err.message.startsWith("bad-model at /chunks/0: "),
  );
});

test("the 68881 extended value keeps every bit and converts to the nearest double", () => {
  assert.equal(ob3d.extendedToNumber(0x3fff0000_80000000_00000000n), 1);
  assert.equal(ob3d.extendedToNumber(0xc0000000_c0000000_00000000n), -3);
  assert.equal(ob3d.numberToExtended(1), 0x3fff0000_80000000_00000000n);
  assert.equal(ob3d.extendedToNumber(ob3d.numberToExtended(Math.PI)), Math.PI);
  assert.equal(ob3d.extendedToNumber(ob3d.numberToExtended(5e-324)), 5e-324);
});
