/**
 * The math module as it was before it was made fast enough for a slider, kept as the reference the
 * faster implementations are tested against (tests/math/fast-vs-reference.test.ts) and benchmarked
 * beside (tests/bench/math.ts). Not part of the package.
 *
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

/**
 * A point at angle ν from the highlight, given twice so that each end keeps full precision: p = cos ν
 * (exact near ν = 90°) and s = sin²(ν/2) = (1 − p)/2 (exact near ν = 0, where 1 − p rounds).
 */
export interface AnglePoint {
  p: number;
  s: number;
}

/**
 * The point with p in [pMin, 1] maximising g(p, s): minimise1D in w = p^m (m, the larger exponent,
 * spreads a narrow peak near p = 1 over w; s = −expm1(log w / m)/2 keeps its precision however large m
 * is) and in p itself (a peak at small p, which w = p^m squeezes below resolution, and where pMin^m
 * underflows), the better of the two.
 */
export function argmaxAngle(g: (p: number, s: number) => number, m: number, pMin = 0): AnglePoint {
  const fromW = (w: number): AnglePoint => {
    const s = w > 0 ? -Math.expm1(Math.log(w) / m) / 2 : 0.5;
    return s <= (1 - pMin) / 2 ? { p: 1 - 2 * s, s } : { p: pMin, s: (1 - pMin) / 2 };
  };
  const fromP = (p: number): AnglePoint => ({ p, s: (1 - p) / 2 });
  const at = (q: AnglePoint) => g(q.p, q.s);
  const wMin = pMin > 0 ? Math.exp(m * Math.log(pMin)) : 0;
  const inW = fromW(minimise1D((w) => -at(fromW(w)), wMin, 1, 64, 1e-12));
  const inP = fromP(minimise1D((p) => -g(p, (1 - p) / 2), pMin, 1, 64, 1e-12));
  return at(inP) > at(inW) ? inP : inW;
}

/**
 * Bisection on a predicate that is false at `lo` and true at `hi` (and flips once in between): the final
 * bracket [a, b], pred(a) false and pred(b) true, with b − a ≤ tol (or as narrow as doubles allow).
 */
export function bisectWhere(
  pred: (x: number) => boolean,
  lo: number,
  hi: number,
  tol: number,
): [number, number] {
  let a = lo,
    b = hi;
  while (b - a > tol) {
    const m = (a + b) / 2;
    if (m <= a || m >= b) break;
    if (pred(m)) b = m;
    else a = m;
  }
  return [a, b];
}

/**
 * The first x in [lo, hi] where g changes sign: a scan of `scan` + 1 even points for the first sign change
 * (so g need not be monotone), then bisection inside it to |Δx| ≤ tol. Null when the scan sees none.
 */
export function firstCrossing(
  g: (x: number) => number,
  lo: number,
  hi: number,
  scan: number,
  tol: number,
): number | null {
  const below = g(lo) < 0;
  let prev = lo;
  for (let k = 1; k <= scan; k++) {
    const x = lo + ((hi - lo) * k) / scan;
    if (g(x) < 0 !== below) {
      const [a, b] = bisectWhere((t) => g(t) < 0 !== below, prev, x, tol);
      return (a + b) / 2;
    }
    prev = x;
  }
  return null;
}
