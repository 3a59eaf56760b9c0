/**
 * Independent references for the issue-6 math tests: first-principles vectors (explicit R and H, not the
 * module's shortcuts) and a brute-force midpoint integrator over the paper's hemisphere of normals.
 */
import { DEG, dot3 as dot, unit3 as unit, type V } from './helpers.ts';

export { DEG, dot, unit, type V };

export const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

/** N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ] (the paper's Figure 4), angles in degrees. */
export const normal = (phiDeg: number, thetaDeg: number): V => {
  const st = Math.sin(thetaDeg * DEG);
  return [-st * Math.cos(phiDeg * DEG), Math.cos(thetaDeg * DEG), st * Math.sin(phiDeg * DEG)];
};

/** The paper frame's light direction for [L,E] = le degrees. */
export const lightDir = (leDeg: number): V => [-Math.sin(leDeg * DEG), 0, Math.cos(leDeg * DEG)];

/** max(x, 0)^e with 0^0 = 1, by Math.pow (not the module's exp/log). */
export const cpow = (x: number, e: number): number => (x > 0 ? Math.pow(x, e) : e === 0 ? 1 : 0);

/** Y = 255((R·E)^r − (N·H)^{fr}) from explicit R = 2(N·L)N − L and H = (L+E)/|L+E| (H's limit if L = −E). */
export function yFromVectors(L: V, N: V, E: V, r: number, f: number, hLimit?: V): number {
  const nl = dot(N, L);
  const R: V = [2 * nl * N[0] - L[0], 2 * nl * N[1] - L[1], 2 * nl * N[2] - L[2]];
  const s: V = [L[0] + E[0], L[1] + E[1], L[2] + E[2]];
  const H = Math.hypot(...s) > 1e-12 ? unit(s) : (hLimit ?? [0, 0, 0]);
  return 255 * (cpow(dot(R, E), r) - cpow(dot(N, H), f * r));
}

/** Y at the paper's (φ, θ) for an eye and a light at distances (Infinity: at infinity): 0 where E·N < 0 or, cut off, N·L ≤ 0. */
export function yFinite(
  o: { leDeg: number; r: number; f?: number; eyeDist?: number; lightDist?: number; cutoff?: boolean },
  phiDeg: number,
  thetaDeg: number,
): number {
  const N = normal(phiDeg, thetaDeg);
  const d = o.eyeDist ?? Infinity,
    dl = o.lightDist ?? Infinity;
  const E: V = d === Infinity ? [0, 0, 1] : unit(sub([0, 0, d], N));
  const ld = lightDir(o.leDeg);
  const L: V = dl === Infinity ? ld : unit(sub([dl * ld[0], 0, dl * ld[2]], N));
  if (dot(E, N) < 0 || (o.cutoff && dot(N, L) <= 0)) return 0;
  return yFromVectors(L, N, E, o.r, o.f ?? 4);
}

/** Y in the paper's frame (eye and light at infinity), [L,E] = 180° with H's limit [−1, 0, 0]. */
export function yInfinite(leDeg: number, phiDeg: number, thetaDeg: number, r: number, f: number): number {
  const L = lightDir(leDeg);
  const hLimit: V = [-Math.sin((leDeg * DEG) / 2), 0, Math.cos((leDeg * DEG) / 2)];
  return yFromVectors(L, normal(phiDeg, thetaDeg), [0, 0, 1], r, f, hLimit);
}

/**
 * ∫ g(N) dΩ over the hemisphere N_z ≥ 0 by the midpoint rule on an m × m grid of (φ, θ) ∈ [0, π]²
 * (dΩ = sin θ dθ dφ); with `even`, θ only over [0, π/2] and doubled (for integrands even in N_y).
 */
export function bruteHemisphere(g: (n: V) => number, m: number, even = false): number {
  const hp = Math.PI / m,
    tMax = even ? Math.PI / 2 : Math.PI,
    mt = even ? m / 2 : m,
    ht = tMax / mt;
  const n: V = [0, 0, 0];
  let sum = 0;
  for (let i = 0; i < m; i++) {
    const ph = (i + 0.5) * hp,
      cp = Math.cos(ph),
      sp = Math.sin(ph);
    for (let j = 0; j < mt; j++) {
      const th = (j + 0.5) * ht,
        st = Math.sin(th);
      n[0] = -st * cp;
      n[1] = Math.cos(th);
      n[2] = st * sp;
      sum += g(n) * st;
    }
  }
  return sum * hp * ht * (even ? 2 : 1);
}

/** `count` values log-spaced from a to b inclusive. */
export const logSpace = (a: number, b: number, count: number): number[] =>
  Array.from({ length: count }, (_, k) => a * Math.pow(b / a, k / (count - 1)));

/** Relative difference |a − b| / max(|b|, floor). */
export const rel = (a: number, b: number, floor = 1e-300): number =>
  Math.abs(a - b) / Math.max(Math.abs(b), floor);
