/**
 * Quadrature over the hemisphere of normals of the paper's frame (Figure 4), N(φ, θ) with φ, θ ∈ [0°, 180°]
 * and dΩ = sin θ dθ dφ: composite Gauss–Legendre rules graded geometrically about the highlight on the
 * lobe's width 1/√n. Why θ rather than cos θ, and how the grading is chosen: src/math/NOTES.md
 * ("Quadrature").
 */
import { DEG } from './angles.ts';
import { finite, inRange, integerInRange } from './validate.ts';

/** Nodes x and weights w of a 1-D rule. */
export interface Rule1D {
  x: Float64Array;
  w: Float64Array;
}

const legendreCache = new Map<number, Rule1D>();

/** P_n(t) and P_n'(t) by the three-term recurrence, written into `out`. */
function legendre(out: Float64Array, n: number, t: number): void {
  let p0 = 1,
    p1 = t;
  for (let k = 2; k <= n; k++) {
    const p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  out[0] = p1;
  out[1] = (n * (t * p1 - p0)) / (t * t - 1);
}

/** The n-point Gauss–Legendre rule on [−1, 1] (Newton on P_n from Chebyshev guesses; exact to degree 2n−1). */
export function gaussLegendre(n: number): Rule1D {
  integerInRange('n', n, 1, 256);
  const cached = legendreCache.get(n);
  if (cached) return cached;
  const x = new Float64Array(n),
    w = new Float64Array(n),
    pd = new Float64Array(2);
  for (let i = 0; i < n; i++) {
    let t = Math.cos((Math.PI * (i + 0.75)) / (n + 0.5));
    for (let it = 0; it < 100; it++) {
      legendre(pd, n, t);
      const dt = (pd[0] as number) / (pd[1] as number);
      t -= dt;
      if (Math.abs(dt) < 1e-15) break;
    }
    legendre(pd, n, t);
    const dp = pd[1] as number;
    x[n - 1 - i] = t;
    w[n - 1 - i] = 2 / ((1 - t * t) * dp * dp);
  }
  const rule = { x, w };
  legendreCache.set(n, rule);
  return rule;
}

/** Breakpoints c ± s·2^k (k ≥ 0) and `extra` clipped to [a, b], with a and b, ascending and distinct. */
function gradedBreaks(a: number, b: number, c: number, s: number, extra: readonly number[]): number[] {
  const pts = [a, b, ...extra.filter((e) => e > a && e < b)];
  if (c > a && c < b) pts.push(c);
  for (let d = s; c - d > a || c + d < b; d *= 2) {
    if (c - d > a && c - d < b) pts.push(c - d);
    if (c + d > a && c + d < b) pts.push(c + d);
  }
  pts.sort((p, q) => p - q);
  return pts.filter((p, i) => i === 0 || p > (pts[i - 1] as number));
}

/** A composite Gauss–Legendre rule for ∫_a^b on panels graded geometrically about c. */
export function gradedRule(
  a: number,
  b: number,
  c: number,
  s: number,
  order = 16,
  extra: readonly number[] = [],
): Rule1D {
  // `order` points a panel; the smallest panel is s wide (breakpoints c ± s·2^k), plus any `extra`
  // breakpoints (put them where the integrand has a kink). Throws a RangeError unless a < b and s > 0.
  finite('a', a);
  finite('b', b);
  if (!(a < b)) throw new RangeError(`a must be below b, got [${a}, ${b}]`);
  finite('c', c);
  if (!(finite('s', s) > 0)) throw new RangeError(`s must be above 0, got ${s}`);
  return compositeRule(gradedBreaks(a, b, c, s, extra), order);
}

/** The composite Gauss–Legendre rule of `order` points a panel on the sorted breakpoints `br`, panel by panel. */
export function compositeRule(br: readonly number[], order: number): Rule1D {
  const gl = gaussLegendre(order);
  const panels = br.length - 1;
  const x = new Float64Array(panels * order),
    w = new Float64Array(panels * order);
  for (let p = 0; p < panels; p++) {
    const lo = br[p] as number,
      hi = br[p + 1] as number;
    const mid = (lo + hi) / 2,
      half = (hi - lo) / 2;
    for (let k = 0; k < order; k++) {
      x[p * order + k] = mid + half * (gl.x[k] as number);
      w[p * order + k] = half * (gl.w[k] as number);
    }
  }
  return { x, w };
}

/**
 * A tensor-product rule on the paper's hemisphere: φ and θ in radians on [0, π], with weights that include
 * dΩ = sin θ dθ dφ, and cos φ, sin φ, cos θ, sin θ precomputed for the integrand.
 */
export interface HemisphereRule {
  cosPhi: Float64Array;
  sinPhi: Float64Array;
  wPhi: Float64Array;
  cosTheta: Float64Array;
  sinTheta: Float64Array;
  wTheta: Float64Array;
}

/** The graded hemisphere rule centred on (φc, θ = 90°), the highlight N = H when φc = 90° − [L,E]/2. */
export function hemisphereRule(
  phiCenterDeg: number,
  scale: number,
  order = 16,
  evenInY = false,
): HemisphereRule {
  // Its smallest panel is `scale` radians in both φ and θ, with `order` Gauss points per panel. A φ
  // breakpoint is put at φc + 90°: for φc = φ_H, N·H = sin θ cos(φ − φ_H) vanishes there, where (N·H)^n is
  // clamped. With `evenInY` the rule covers θ ∈ [0°, 90°] only, with doubled weights: exact for integrands
  // even in N_y = cos θ, as every integrand here is (L, E and the eye and light positions lie in the xz-
  // plane, so the mirror y → −y maps the configuration onto itself), at half the cost.
  inRange('phiCenter', phiCenterDeg, 0, 180);
  const rp = gradedRule(0, Math.PI, phiCenterDeg * DEG, scale, order, [(phiCenterDeg + 90) * DEG]);
  const rt = gradedRule(0, evenInY ? Math.PI / 2 : Math.PI, Math.PI / 2, scale, order);
  const k = evenInY ? 2 : 1;
  return {
    cosPhi: rp.x.map((p) => Math.cos(p)),
    sinPhi: rp.x.map((p) => Math.sin(p)),
    wPhi: rp.w,
    cosTheta: rt.x.map((t) => Math.cos(t)),
    sinTheta: rt.x.map((t) => Math.sin(t)),
    wTheta: rt.w.map((w, j) => k * w * Math.sin(rt.x[j] as number)),
  };
}

/** ∫ g(N) dΩ over the hemisphere N_z ≥ 0 with the given rule (g gets N's components: no allocation). */
export function integrateHemisphere(
  rule: HemisphereRule,
  g: (nx: number, ny: number, nz: number) => number,
): number {
  // The rule is exact for a constant: Σ w = 2π up to rounding.
  const { cosPhi, sinPhi, wPhi, cosTheta, sinTheta, wTheta } = rule;
  let total = 0;
  for (let i = 0; i < cosPhi.length; i++) {
    const cp = cosPhi[i] as number,
      sp = sinPhi[i] as number;
    let row = 0;
    for (let j = 0; j < cosTheta.length; j++) {
      const st = sinTheta[j] as number;
      row += (wTheta[j] as number) * g(-st * cp, cosTheta[j] as number, st * sp);
    }
    total += (wPhi[i] as number) * row;
  }
  return total;
}

/** The highlight's angular scale in radians, 1/√(1 + max(n, 4r)) (eq. 5's Taylor argument). */
export function lobeWidth(n: number, r: number): number {
  // Both lobes fall like exp(−2rν²) and exp(−nν²/2) near H, so that is the narrower one's width. The
  // hemisphere rules and the finite-eye grid are graded on it.
  return 1 / Math.sqrt(1 + Math.max(n, 4 * r));
}

/** The x below which max(x, 0)^e < 1e-30, so an integrand may skip the term; −Infinity for e = 0 (x^0 = 1). */
export function negligibleBelow(e: number): number {
  return e > 0 ? Math.pow(1e-30, 1 / e) : -Infinity;
}
