/**
 * Independent references for the math module's edge cases, written from the paper's definitions alone
 * (explicit R = 2(N·L)N − L and H = (L+E)/|L+E|, Math.pow, nothing imported from src/): Y at a normal of
 * the paper's frame, a dense brute-force search for its extremes (a grid, log-spaced rows down to the
 * pole for suprema on the cut-off's boundary, then zoomed grids), and the RMS of Y by nested adaptive
 * Gauss–Kronrod quadrature in polar coordinates about H, a parametrisation the module does not use.
 */

export type V3 = [number, number, number];

const RAD = Math.PI / 180;

/** [sin, cos] of an angle in degrees, exact at multiples of 90° (the frame's L must not be a rounding off). */
export function sinCosRef(deg: number): [number, number] {
  const k = deg / 90;
  if (Number.isInteger(k)) {
    const table: [number, number][] = [
      [0, 1],
      [1, 0],
      [0, -1],
      [-1, 0],
    ];
    return table[((k % 4) + 4) % 4] as [number, number];
  }
  return [Math.sin(deg * RAD), Math.cos(deg * RAD)];
}

const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** L, E and H of the paper's frame for [L,E] = le degrees (H's limit [−1, 0, 0] at 180°). */
export function frame(le: number): { L: V3; E: V3; H: V3 } {
  const [s, c] = sinCosRef(le);
  const L: V3 = [-s, 0, c],
    E: V3 = [0, 0, 1];
  const sum: V3 = [L[0], 0, L[2] + 1];
  const len = Math.hypot(sum[0], sum[2]);
  const H: V3 = len > 0 ? [sum[0] / len, 0, sum[2] / len] : [-1, 0, 0];
  return { L, E, H };
}

/** max(x, 0)^e with 0^0 = 1. */
const pw = (x: number, e: number) => (x > 0 ? Math.pow(x, e) : e === 0 ? 1 : 0);

/** Y = 255((R·E)^r − (N·H)^{fr}) as a function of the unit normal N (0 where `cutoff` and N·L ≤ 0). */
export function yOfNormal(le: number, r: number, f: number, cutoff = false): (N: V3) => number {
  const { L, E, H } = frame(le);
  return (N) => {
    const nl = dot(N, L);
    if (cutoff && nl <= 0) return 0;
    const R: V3 = [2 * nl * N[0] - L[0], 2 * nl * N[1] - L[1], 2 * nl * N[2] - L[2]];
    return 255 * (pw(dot(R, E), r) - pw(dot(N, H), f * r));
  };
}

/** Y at the unit normal N. */
export function yAtNormal(le: number, N: V3, r: number, f: number, cutoff = false): number {
  return yOfNormal(le, r, f, cutoff)(N);
}

/** N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ] in degrees (Figure 4). */
export function normalAt(phi: number, theta: number): V3 {
  const [sp, cp] = sinCosRef(phi),
    [st, ct] = sinCosRef(theta);
  return [-st * cp, ct, st * sp];
}

/** Y at the paper's (φ, θ) in degrees. */
export function yAt(le: number, phi: number, theta: number, r: number, f: number, cutoff = false): number {
  return yAtNormal(le, normalAt(phi, theta), r, f, cutoff);
}

export interface Extreme {
  value: number;
  phi: number;
  theta: number;
}

/**
 * The largest and smallest Y over φ ∈ [0°, 180°], θ ∈ [0°, 90°] (Y is even in cos θ): a grid of spacing
 * `h` degrees plus rows at θ = 10^−k° (k = 300, 297, … 3, so a supremum approached at the pole shows), then
 * repeated 11 × 11 zooms about the best cells of each sign.
 */
export function bruteExtremes(
  y: (phi: number, theta: number) => number,
  h = 0.25,
): { max: Extreme; min: Extreme } {
  const thetas: number[] = [];
  for (let k = 300; k >= 1; k -= 3) thetas.push(Math.pow(10, -k));
  for (let t = 0; t <= 90 + 1e-9; t += h) thetas.push(t);
  const phis: number[] = [];
  for (let p = 0; p <= 180 + 1e-9; p += h) phis.push(p);
  const values = new Float64Array(phis.length * thetas.length);
  phis.forEach((p, i) => thetas.forEach((t, j) => (values[i * thetas.length + j] = y(p, t))));
  const cell = (k: number): Extreme => ({
    value: values[k] as number,
    phi: phis[Math.floor(k / thetas.length)] as number,
    theta: thetas[k % thetas.length] as number,
  });
  const zoom = (start: Extreme, sign: number): Extreme => {
    let best = start;
    for (let w = h, level = 0; level < 40 && w > 1e-12; level++, w /= 3) {
      const c = best;
      for (let i = -5; i <= 5; i++) {
        for (let j = -5; j <= 5; j++) {
          const p = Math.min(180, Math.max(0, c.phi + (i * w) / 5)),
            t = Math.min(90, Math.max(0, c.theta + (j * w) / 5));
          const v = y(p, t);
          if (sign * v > sign * best.value) best = { value: v, phi: p, theta: t };
        }
      }
    }
    return best;
  };
  const pick = (sign: number): Extreme => {
    const sorted = Float64Array.from(values, (v) => sign * v).sort();
    const cut = sorted[sorted.length - 24] as number;
    const top: Extreme[] = [];
    for (let k = 0; k < values.length && top.length < 24; k++) {
      if (sign * (values[k] as number) >= cut) top.push(cell(k));
    }
    return top.map((c) => zoom(c, sign)).reduce((a, b) => (sign * b.value > sign * a.value ? b : a));
  };
  return { max: pick(1), min: pick(-1) };
}

/** The extreme of larger magnitude, signed (the positive one on a tie), as Table 3 reports it. */
export function bruteMaxError(le: number, r: number, f: number, cutoff = false, h = 0.25): Extreme {
  const y = yOfNormal(le, r, f, cutoff);
  const { max, min } = bruteExtremes((p, t) => y(normalAt(p, t)), h);
  return max.value >= -min.value ? max : min;
}

/** ∫_a^b g by adaptive 7/15-point Gauss–Kronrod to absolute tolerance `tol` (depth-limited). */
export function adaptiveGK(g: (x: number) => number, a: number, b: number, tol: number, depth = 50): number {
  const c = (a + b) / 2,
    h = (b - a) / 2;
  const mid = g(c);
  let k15 = (KW[0] as number) * mid,
    g7 = (GW[0] as number) * mid;
  for (let i = 1; i < KX.length; i++) {
    const dx = h * (KX[i] as number);
    const s = g(c - dx) + g(c + dx);
    k15 += (KW[i] as number) * s;
    if (i % 2 === 0) g7 += (GW[i / 2] as number) * s;
  }
  k15 *= h;
  g7 *= h;
  if (Math.abs(k15 - g7) <= tol || depth === 0) return k15;
  return adaptiveGK(g, a, c, tol / 2, depth - 1) + adaptiveGK(g, c, b, tol / 2, depth - 1);
}

const KX = [
  0, 0.20778495500789848, 0.4058451513773972, 0.5860872354676911, 0.7415311855993945, 0.8648644233597691,
  0.9491079123427585, 0.9914553711208126,
];
const KW = [
  0.20948214108472782, 0.20443294007529889, 0.19035057806478542, 0.1690047266392679, 0.14065325971552592,
  0.10479001032225019, 0.06309209262997856, 0.022935322010529224,
];
const GW = [0.4179591836734694, 0.3818300505051189, 0.27970539148927664, 0.1294849661688697];

/** ∫ over [a, b] split at `breaks` (each piece adaptive). */
function piecewise(g: (x: number) => number, pts: number[], tol: number): number {
  const p = [...new Set(pts)].sort((x, y) => x - y);
  let sum = 0;
  for (let i = 0; i + 1 < p.length; i++) sum += adaptiveGK(g, p[i] as number, p[i + 1] as number, tol);
  return sum;
}

/** Breakpoints 0, w, 2w, 4w, … below `end`, and `end`: a narrow lobe at 0 is never stepped over. */
function graded(w: number, end: number): number[] {
  const pts = [0, end];
  for (let d = w; d < end; d *= 2) pts.push(d);
  return pts;
}

/**
 * √(∫ Y² dΩ / 2π) over the hemisphere N_z ≥ 0, no cut-off, in polar coordinates (ν, ψ) about H:
 * N = cos ν·H + sin ν(cos ψ·K + sin ψ·ŷ), K = [cos β, 0, sin β], dΩ = sin ν dν dψ, ν up to the horizon
 * N_z = 0 (ν = 90° + atan2(cos ψ sin β, cos β)); ψ ∈ [0, π] doubled (Y is even in N_y).
 */
export function bruteRms(le: number, r: number, f: number, tol = 1e-7): number {
  const beta = (le / 2) * RAD;
  const { H } = frame(le);
  const [sb, cb] = sinCosRef(le / 2);
  const K: V3 = [cb, 0, sb];
  const w = 0.25 / Math.sqrt(1 + Math.max(f * r, 4 * r));
  const yN = yOfNormal(le, r, f);
  const inner = (psi: number) => {
    const cp = Math.cos(psi),
      sp = Math.sin(psi);
    const nuMax = Math.min(Math.PI, Math.PI / 2 + Math.atan2(cp * Math.sin(beta), Math.cos(beta)));
    if (!(nuMax > 0)) return 0;
    const g = (nu: number) => {
      const c = Math.cos(nu),
        s = Math.sin(nu);
      const y = yN([c * H[0] + s * cp * K[0], s * sp, c * H[2] + s * cp * K[2]]);
      return y * y * s;
    };
    return piecewise(
      g,
      graded(w, nuMax).filter((x) => x <= nuMax),
      tol,
    );
  };
  // The R.E lobe stretches along the meridian ψ = 90° (narrowly so near [L,E] = 180°): grade about it too.
  const psiBreaks = graded(w, Math.PI / 2).flatMap((d) => [Math.PI / 2 - d, Math.PI / 2 + d]);
  const total = 2 * piecewise(inner, psiBreaks, tol * 10);
  return Math.sqrt(total / (2 * Math.PI));
}

/**
 * The RMS at [L,E] = 0, where Y depends only on p = N·H = N·E: R·E = 2p² − 1, dΩ = 2π dp, so
 * RMS² = ∫_0^1 Y(p)² dp with Y(p) = 255(max(2p² − 1, 0)^r − p^{fr}) — a 1-D integral, split where
 * 2p² − 1 = 0 (exact to rounding for integer exponents up to degree 22, as Kronrod's rule is).
 */
export function rmsAtZero(r: number, f: number): number {
  const g = (p: number) => {
    const y = 255 * (pw(2 * p * p - 1, r) - pw(p, f * r));
    return y * y;
  };
  return Math.sqrt(piecewise(g, [0, Math.SQRT1_2, 1], 1e-7));
}
