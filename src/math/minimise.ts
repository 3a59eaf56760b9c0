/**
 * One-dimensional searches shared by Table 3's maxima (maxima.ts), the best factor (best-factor.ts) and
 * the levels the prose quotes (thresholds.ts).
 */

const GOLDEN = (Math.sqrt(5) - 1) / 2;

/** The x in [lo, hi] minimising g: an even scan, then Brent's method to a bracket of at most tol. */
export function minimise1D(
  g: (x: number) => number,
  lo: number,
  hi: number,
  scan: number,
  tol: number,
): number {
  // The scan has `scan` + 1 points; Brent's method (parabolic steps through the three best points, golden-
  // section steps where a parabola would not shrink the bracket fast enough) refines between the best
  // point's neighbours. g should be unimodal within the scan spacing. The best point seen wins, the
  // bracket's ends included: at a kink (where R·E reaches 0, and for r < 1 the R.E term rises like a root)
  // the bracket's interior points may lie on the steep side.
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
  const a = Math.max(lo, best - step),
    b = Math.min(hi, best + step);
  const m = brent(g, a, b, tol);
  for (const x of [m.x, a, b]) {
    const v = x === m.x ? m.v : g(x);
    if (v < bestV) {
      bestV = v;
      best = x;
    }
  }
  return best;
}

/** 1 − the golden ratio's inverse: a golden-section step's share of the larger part of the bracket. */
const GOLDEN_STEP = 1 - GOLDEN;

/**
 * Brent's minimisation in [a, b] (Brent 1973, "Algorithms for Minimization without Derivatives", ch. 5):
 * x the best point so far, w and v the two before it; a parabola through them where it falls inside the
 * bracket and shrinks it by more than half the step before last, a golden-section step otherwise; until
 * the bracket about x is at most tol wide. Returns x and g(x).
 */
function brent(g: (x: number) => number, lo: number, hi: number, tol: number): { x: number; v: number } {
  let a = lo,
    b = hi;
  let x = a + GOLDEN_STEP * (b - a),
    w = x,
    v = x;
  let fx = g(x),
    fw = fx,
    fv = fx;
  let d = 0,
    e = 0;
  const tol1 = tol / 4,
    tol2 = 2 * tol1;
  while (b - a > tol && Math.abs(x - (a + b) / 2) > tol2 - (b - a) / 2) {
    const mid = (a + b) / 2;
    let golden = true;
    if (Math.abs(e) > tol1) {
      const r0 = (x - w) * (fx - fv);
      let q = (x - v) * (fx - fw);
      let p = (x - v) * q - (x - w) * r0;
      q = 2 * (q - r0);
      if (q > 0) p = -p;
      else q = -q;
      const eBefore = e;
      if (Math.abs(p) < Math.abs(0.5 * q * eBefore) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const u = x + d;
        if (u - a < tol2 || b - u < tol2) d = mid > x ? tol1 : -tol1;
        golden = false;
      }
    }
    if (golden) {
      e = (x < mid ? b : a) - x;
      d = GOLDEN_STEP * e;
    }
    const u = x + (Math.abs(d) >= tol1 ? d : d > 0 ? tol1 : -tol1);
    const fu = g(u);
    if (fu <= fx) {
      if (u < x) b = x;
      else a = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      if (u < x) a = u;
      else b = u;
      if (fu <= fw || w === x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v === x || v === w) {
        v = u;
        fv = fu;
      }
    }
  }
  return { x, v: fx };
}

/**
 * A point at angle ν from the highlight, given twice so that each end keeps full precision: p = cos ν
 * (exact near ν = 90°) and s = sin²(ν/2) = (1 − p)/2 (exact near ν = 0, where 1 − p rounds).
 */
export interface AnglePoint {
  p: number;
  s: number;
}

/** The point with p in [pMin, 1] maximising g(p, s): the better of minimise1D in w = p^m and in p. */
export function argmaxAngle(g: (p: number, s: number) => number, m: number, pMin = 0): AnglePoint {
  // m, the larger exponent, spreads a narrow peak near p = 1 over w; s = −expm1(log w / m)/2 keeps its
  // precision however large m is. The search in p itself finds a peak at small p, which w = p^m squeezes
  // below resolution, and where pMin^m underflows.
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

/** Bisection on a predicate false at `lo` and true at `hi`: the final bracket [a, b], b − a ≤ tol. */
export function bisectWhere(
  pred: (x: number) => boolean,
  lo: number,
  hi: number,
  tol: number,
): [number, number] {
  // The predicate flips once in between; pred(a) is false and pred(b) true, with b − a ≤ tol or as narrow as
  // doubles allow.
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

/** A bracket [a, b] of g's zero (g(a) < 0 ≤ g(b), as at lo and hi) narrowed to b − a ≤ tol by Brent's method. */
export function brentBracket(
  g: (x: number) => number,
  lo: number,
  hi: number,
  gLo: number,
  gHi: number,
  tol: number,
): [number, number] {
  // Brent 1973, ch. 4 (netlib's zeroin): inverse quadratic or secant steps where they shrink the bracket
  // fast enough, bisection where not, so never many more evaluations than bisection. b is the best
  // estimate, c the other end of the bracket (g(b) and g(c) on either side of 0, taking 0 as positive), a
  // the previous b.
  const pos = (v: number) => v >= 0;
  let a = lo,
    fa = gLo,
    b = hi,
    fb = gHi,
    c = lo,
    fc = gLo,
    d = hi - lo,
    e = d;
  for (let it = 0; it < 200; it++) {
    if (pos(fb) === pos(fc)) {
      [c, fc] = [a, fa];
      d = e = b - a;
    }
    if (Math.abs(fc) < Math.abs(fb)) {
      [a, fa] = [b, fb];
      [b, fb] = [c, fc];
      [c, fc] = [a, fa];
    }
    const half = tol / 2,
      m = (c - b) / 2;
    if (Math.abs(m) <= half) break;
    if (Math.abs(e) >= half && Math.abs(fa) > Math.abs(fb)) {
      // Inverse quadratic interpolation through a, b, c, or the secant through a and b.
      const s = fb / fa;
      let p: number, q: number;
      if (a === c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const qa = fa / fc,
          rb = fb / fc;
        p = s * (2 * m * qa * (qa - rb) - (b - a) * (rb - 1));
        q = (qa - 1) * (rb - 1) * (s - 1);
      }
      if (p > 0) q = -q;
      else p = -p;
      if (2 * p < Math.min(3 * m * q - Math.abs(half * q), Math.abs(e * q))) {
        e = d;
        d = p / q;
      } else d = e = m;
    } else d = e = m;
    [a, fa] = [b, fb];
    b += Math.abs(d) > half ? d : m > 0 ? half : -half;
    fb = g(b);
  }
  return pos(fb) ? [c, b] : [b, c];
}

/** The first x in [lo, hi] where g changes sign, to |Δx| ≤ tol, or null. */
export function firstCrossing(
  g: (x: number) => number,
  lo: number,
  hi: number,
  scan: number,
  tol: number,
): number | null {
  // A scan of `scan` + 1 even points finds the first sign change (so g need not be monotone), then
  // brentBracket narrows it. Null when the scan sees none.
  const gLo = g(lo),
    below = gLo < 0;
  let prev = lo,
    gPrev = gLo;
  for (let k = 1; k <= scan; k++) {
    const x = lo + ((hi - lo) * k) / scan,
      gx = g(x);
    if (gx < 0 !== below) {
      // Oriented so that the bracket's left end is the negative one.
      const sign = below ? 1 : -1;
      const [a, b] = brentBracket((t) => sign * g(t), prev, x, sign * gPrev, sign * gx, tol);
      return (a + b) / 2;
    }
    prev = x;
    gPrev = gx;
  }
  return null;
}

/** A function's value and its first two derivatives at a point, and optionally its third. */
export interface Slopes {
  s: number;
  ds: number;
  d2s: number;
  d3s?: number;
}

/** The step to the zero of g′ from a point: Halley's (cubic convergence) given g‴, else Newton's; NaN where g″ ≤ 0. */
function slopeStep(v: Slopes): number {
  if (!(v.d2s > 0)) return NaN;
  const newton = -v.ds / v.d2s;
  if (v.d3s === undefined) return newton;
  // Halley: −2g′g″ / (2g″² − g′g‴), the Newton step when the denominator has the wrong sign.
  const den = 2 * v.d2s * v.d2s - v.ds * v.d3s;
  return den > 0 ? (-2 * v.ds * v.d2s) / den : newton;
}

/** The x in [lo, hi] minimising a smooth unimodal g given with its derivatives, to |Δx| ≤ tol, and g there. */
export function minimiseBySlope(
  g: (x: number) => Slopes,
  lo: number,
  hi: number,
  tol: number,
  guess = (lo + hi) / 2,
): { x: number; at: Slopes } {
  // Newton steps (Halley's when g gives g‴) from the guess, kept inside the bracket where g′ changes sign
  // (bisection when a step leaves it or g″ ≤ 0). Until a point is seen on one side, that side's end of
  // [lo, hi] stands in for it (g′ < 0 left of the minimum and > 0 right of it, g being unimodal); a step
  // past such an end checks it: the end is the answer when g rises from lo (falls to hi). The x returned
  // is the last one evaluated, within tol of the next step.
  let a = lo,
    b = hi,
    seenA = false,
    seenB = false;
  let x = Math.min(hi, Math.max(lo, guess));
  for (let it = 0; ; it++) {
    const v = g(x);
    if (v.ds === 0) return { x, at: v };
    if (v.ds < 0) [a, seenA] = [x, true];
    else [b, seenB] = [x, true];
    const newton = x + slopeStep(v);
    // A step within tol (down to one that rounds to x itself) is convergence.
    if (Math.abs(newton - x) <= tol) return { x, at: v };
    if (!seenA && newton <= lo) {
      const end = g(lo);
      if (end.ds >= 0) return { x: lo, at: end };
      seenA = true;
    }
    if (!seenB && newton >= hi) {
      const end = g(hi);
      if (end.ds <= 0) return { x: hi, at: end };
      seenB = true;
    }
    const next = newton > a && newton < b ? newton : (a + b) / 2;
    if (Math.abs(next - x) <= tol || b - a <= tol || it >= 100) return { x, at: v };
    x = next;
  }
}
