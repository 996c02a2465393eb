// Selecting control points of a surface net: keys "i,j", rows, columns, the boundary, a box.
// View logic only: which points the user means; the server gets the indices (fixed).

export type Key = string;

export function key(i: number, j: number): Key {
  return `${i},${j}`;
}

export function parseKey(k: Key): [number, number] {
  const [i, j] = k.split(",").map(Number);
  return [i, j];
}

/** Every point of the rows (``axis`` 0: first index) or columns (1) the selection touches. */
export function lines(selected: Set<Key>, nu: number, nv: number, axis: 0 | 1): Set<Key> {
  const out = new Set<Key>();
  for (const k of selected) {
    const [i, j] = parseKey(k);
    if (axis === 0) for (let b = 0; b < nv; b++) out.add(key(i, b));
    else for (let a = 0; a < nu; a++) out.add(key(a, j));
  }
  return out;
}

/** The border rows and columns of an nu x nv net; a periodic direction has no border. */
export function boundary(nu: number, nv: number, periodic: boolean[] = [false, false]): Set<Key> {
  const out = new Set<Key>();
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const onU = !periodic[0] && (i === 0 || i === nu - 1);
      const onV = !periodic[1] && (j === 0 || j === nv - 1);
      if (onU || onV) out.add(key(i, j));
    }
  return out;
}

/** The points (row-major screen positions of an nu x nv net) inside the box. */
export function inBox(
  screen: { x: number; y: number }[],
  nv: number,
  box: [number, number, number, number],
): Set<Key> {
  const [x0, y0, x1, y1] = box;
  const out = new Set<Key>();
  screen.forEach((p, k) => {
    if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) out.add(key(Math.floor(k / nv), k % nv));
  });
  return out;
}

/** The keys as sorted [i, j] pairs (what POST /api/sculpt takes as ``fixed``). */
export function indices(keys: Set<Key>): [number, number][] {
  return [...keys].map(parseKey).sort((a, b) => a[0] - b[0] || a[1] - b[1]);
}
