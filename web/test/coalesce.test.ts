import { test } from "node:test";
import assert from "node:assert/strict";
import { Coalescer } from "../src/coalesce";

test("one message in flight, only the latest waits, the last one is always sent", async () => {
  const sent: number[] = [];
  let release: (() => void) | null = null;
  const c = new Coalescer<number>((v) => {
    sent.push(v);
    return new Promise<void>((r) => (release = r));
  });
  c.push(1); // sent at once
  c.push(2);
  c.push(3); // replaces 2
  assert.deepEqual(sent, [1]);
  assert.equal(c.inFlight, true);
  release!();
  await new Promise((r) => setTimeout(r, 0));
  assert.deepEqual(sent, [1, 3]);
  const idle = c.idle();
  release!();
  await idle;
  assert.deepEqual(sent, [1, 3]);
  assert.equal(c.inFlight, false);
});

test("a failing send does not stop the pump", async () => {
  const sent: number[] = [];
  const c = new Coalescer<number>(async (v) => {
    sent.push(v);
    if (v === 1) throw new Error("boom");
  });
  c.push(1);
  c.push(2);
  await c.idle();
  assert.deepEqual(sent, [1, 2]);
});
