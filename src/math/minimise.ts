/**
 * One-dimensional searches shared by Table 3's maxima (maxima.ts), the best factor (best-factor.ts) and
 * the levels the prose quotes (thresholds.ts).
 */

const GOLDEN = (Math.sqrt(5) - 1) / 2;

/**
 * The x in [lo, hi] minimising g: a scan of `scan` + 1 even points, then golden-section refinement between
 * the best point's neighbours to |Δx| ≤ tol. g should be unimodal within the scan spacing. The best point
 * seen wins, the bracket's ends included: at a kink (where R·E reaches 0, and for r < 1 the R.E term rises
 * like a root) the bracket's interior points may lie on the steep side.
 */
export function minimise1D(
  g: (x: number) => number,
  lo: number,
  hi: number,
  scan: number,
  tol: number,
): number {
  let best = lo,
    bestV = Infinity;
  for (let k = 0; k <= scan; k++) {
    const x = lo + ((hi - lo) * k) / scan,
      v = g(x);
    if (v < bestV) {
      bestV = v;
      best = x;
    }
  }
  const step = (hi - lo) / scan;
  let a = Math.max(lo, best - step),
    b = Math.min(hi, best + step);
  let x1 = b - GOLDEN * (b - a),
    x2 = a + GOLDEN * (b - a);
  let v1 = g(x1),
    v2 = g(x2);
  while (b - a > tol) {
    if (v1 > v2) {
      a = x1;
      x1 = x2;
      v1 = v2;
      x2 = a + GOLDEN * (b - a);
      v2 = g(x2);
    } else {
      b = x2;
      x2 = x1;
      v2 = v1;
      x1 = b - GOLDEN * (b - a);
      v1 = g(x1);
    }
  }
  for (const x of [x1, x2, a, b]) {
    const v = x === x1 ? v1 : x === x2 ? v2 : g(x);
    if (v < bestV) {
      bestV = v;
      best = x;
    }
  }
  return best;
}

/** The p in [pMin, 1] maximising g, by minimise1D in w = p^m (m, the larger exponent, spreads a narrow peak near p = 1 over w). */
export function argmaxP(g: (p: number) => number, m: number, pMin = 0): number {
  const inv = 1 / m;
  return Math.pow(
    minimise1D((w) => -g(Math.pow(w, inv)), Math.pow(pMin, m), 1, 64, 1e-12),
    inv,
  );
}

/**
 * The x in [lo, hi] where g changes sign, by bisection to |Δx| ≤ tol: g(lo) and g(hi) must have opposite
 * signs (g continuous and monotone in between, so the crossing is unique). Throws a RangeError otherwise.
 */
export function bisect(g: (x: number) => number, lo: number, hi: number, tol: number): number {
  let gLo = g(lo);
  const gHi = g(hi);
  if (!(gLo * gHi <= 0)) throw new RangeError(`no sign change of g between ${lo} and ${hi}`);
  let a = lo,
    b = hi;
  while (b - a > tol) {
    const m = (a + b) / 2,
      gm = g(m);
    if (gLo * gm <= 0) b = m;
    else {
      a = m;
      gLo = gm;
    }
  }
  return (a + b) / 2;
}
