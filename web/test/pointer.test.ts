import { test } from "node:test";
import assert from "node:assert/strict";
import { followPointer } from "../src/pointer";

const ev = (type: string, x: number): Event => Object.assign(new Event(type), { clientX: x });

test("moves until the pointerup, which ends the drag once with its own event", () => {
  const target = new EventTarget();
  const moves: number[] = [];
  const ends: number[] = [];
  followPointer(
    target,
    (e) => moves.push(e.clientX),
    (e) => ends.push(e.clientX),
  );
  target.dispatchEvent(ev("pointermove", 1));
  target.dispatchEvent(ev("pointermove", 2));
  target.dispatchEvent(ev("pointercancel", 3)); // not a stop without `cancel`
  target.dispatchEvent(ev("pointermove", 4));
  target.dispatchEvent(ev("pointerup", 5));
  target.dispatchEvent(ev("pointermove", 6)); // the listeners are gone
  target.dispatchEvent(ev("pointerup", 7));
  assert.deepEqual(moves, [1, 2, 4]);
  assert.deepEqual(ends, [5]);
});

test("with cancel, a pointercancel ends the drag and removes the pointerup listener too", () => {
  const target = new EventTarget();
  const moves: number[] = [];
  const ends: string[] = [];
  followPointer(target, (e) => moves.push(e.clientX), (e) => ends.push(e.type), { cancel: true });
  target.dispatchEvent(ev("pointermove", 1));
  target.dispatchEvent(ev("pointercancel", 2));
  target.dispatchEvent(ev("pointermove", 3));
  target.dispatchEvent(ev("pointerup", 4));
  assert.deepEqual(moves, [1]);
  assert.deepEqual(ends, ["pointercancel"]);
});

test("two drags on one target are independent", () => {
  const target = new EventTarget();
  const a: number[] = [];
  const b: number[] = [];
  followPointer(target, (e) => a.push(e.clientX));
  target.dispatchEvent(ev("pointerup", 0));
  followPointer(target, (e) => b.push(e.clientX));
  target.dispatchEvent(ev("pointermove", 1));
  assert.deepEqual(a, []);
  assert.deepEqual(b, [1]);
});
