// Incremental update of a view's DOM: the elements of the new scene are compared with those of
// the previous one, and only the attributes and texts that changed are written. While a control
// point is dragged most of the main view (grid, labels, far control points, equivalent squares)
// stays the same; re-parsing its whole SVG with innerHTML on every step made the browser rebuild
// and restyle ~200 elements per step.
import type { El } from "./render2d";

export const SVG_NS = "http://www.w3.org/2000/svg";

/** The part of the DOM `patch` uses (an Element and its Document satisfy it). */
export interface PatchParent<N extends PatchChild> {
  readonly childElementCount: number;
  readonly children: ArrayLike<N>;
  readonly ownerDocument: { createElementNS(ns: string, tag: string): N } | null;
  replaceChildren(...nodes: N[]): void;
  replaceChild(node: N, child: N): unknown;
}

export interface PatchChild {
  setAttribute(name: string, value: string): void;
  textContent: string | null;
}

function create<N extends PatchChild>(doc: { createElementNS(ns: string, tag: string): N }, e: El): N {
  const node = doc.createElementNS(SVG_NS, e.t);
  for (let i = 0; i < e.a.length; i += 2) node.setAttribute(e.a[i], e.a[i + 1]);
  if (e.x !== undefined) node.textContent = e.x;
  return node;
}

function sameShape(p: El, n: El): boolean {
  if (p.t !== n.t || p.a.length !== n.a.length || (p.x === undefined) !== (n.x === undefined)) return false;
  for (let i = 0; i < p.a.length; i += 2) if (p.a[i] !== n.a[i]) return false;
  return true;
}

/** Make `parent`'s children the elements `next`, given that they are `prev` (what the last call
 * returned, or undefined: rebuild). Returns `next` (the `prev` of the following call). */
export function patch<N extends PatchChild>(parent: PatchParent<N>, prev: El[] | undefined, next: El[]): El[] {
  const doc = parent.ownerDocument!;
  if (!prev || prev.length !== next.length || parent.childElementCount !== prev.length) {
    parent.replaceChildren(...next.map((e) => create(doc, e)));
    return next;
  }
  const kids = parent.children;
  for (let i = 0; i < next.length; i++) {
    const p = prev[i];
    const n = next[i];
    const node = kids[i];
    if (!sameShape(p, n)) {
      parent.replaceChild(create(doc, n), node);
      continue;
    }
    for (let j = 1; j < n.a.length; j += 2) if (p.a[j] !== n.a[j]) node.setAttribute(n.a[j - 1], n.a[j]);
    if (p.x !== n.x) node.textContent = n.x ?? "";
  }
  return next;
}
