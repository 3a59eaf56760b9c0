/**
 * The quadrature behind rmsPixelError: ∫ Y² dΩ over the paper's hemisphere of normals, with every panel
 * edge on a kink of the integrand. Y² is smooth except where a clamp acts — R·E = 0 and N·H = 0 — so the
 * composite Gauss–Legendre rule of hemisphere.ts, graded about H on the lobe's width, is split there: in φ
 * at N·H = 0 (φ_H + 90°) and where the R·E = 0 curve meets the plane of L and E (φ = 45° − a/2, 135° − a/2),
 * and, for each φ node, in θ where R·E = 0 crosses that meridian (sin²θ = cos a / (2 sin φ (N·L / sin θ))).
 * Near each kink the panels shrink geometrically, so that fractional powers (x^r, x^n with r, n not
 * integers) converge as fast as smooth integrands do.
 */
import { cosDeg, DEG, sinDeg } from './angles.ts';
import { gaussLegendre, lobeWidth, negligibleBelow } from './hemisphere.ts';
import { clampedPow } from './models.ts';

/** Gauss points per panel. */
const ORDER = 12;
/** Geometric refinement toward a kink: panels of d·RATIO^k, k = 1 … LEVELS, on each side. */
const RATIO = 0.2;
const LEVELS = 3;

/**
 * Sorted distinct breakpoints in [a, b]: c ± s·2^k and a + s·2^k, b − s·2^k (near [L,E] = 180° the R.E lobe
 * hugs the horizon N_z = 0, the domain's edges, as closely as it hugs H), and each kink with panels
 * shrinking toward it.
 */
function breaks(a: number, b: number, c: number, s: number, kinks: readonly number[]): number[] {
  const pts = [a, b];
  if (c > a && c < b) pts.push(c);
  for (let d = s; c - d > a || c + d < b; d *= 2) pts.push(c - d, c + d);
  for (let d = s; a + d < b; d *= 2) pts.push(a + d, b - d);
  for (const k of kinks) {
    if (!(k >= a && k <= b)) continue;
    pts.push(k);
    for (let j = 1, d = s * RATIO; j <= LEVELS; j++, d *= RATIO) pts.push(k - d, k + d);
  }
  const inside = pts.filter((p) => p >= a && p <= b).sort((p, q) => p - q);
  return inside.filter((p, i) => i === 0 || p > (inside[i - 1] as number));
}

/** Nodes and weights of the composite rule on the given breakpoints, appended to xs and ws. */
function nodes(br: readonly number[], xs: number[], ws: number[]): void {
  const gl = gaussLegendre(ORDER);
  for (let p = 0; p + 1 < br.length; p++) {
    const lo = br[p] as number,
      hi = br[p + 1] as number;
    const mid = (lo + hi) / 2,
      half = (hi - lo) / 2;
    for (let k = 0; k < ORDER; k++) {
      xs.push(mid + half * (gl.x[k] as number));
      ws.push(half * (gl.w[k] as number));
    }
  }
}

/**
 * The quadrature's nodes for one [L,E] and r: weight (dΩ and the doubling included), 255·(R·E)^r, and
 * log N·H (−Infinity where N·H ≤ 0), so that (N·H)^n costs one exp.
 */
export interface RmsNodes {
  w: Float64Array;
  a: Float64Array;
  logNh: Float64Array;
}

/** The θ in (0, π/2) where R·E = 0 on the meridian at φ (R·E = 2 sin²θ sin φ·A − cos a), or NaN if none. */
function reKinkTheta(lx: number, lz: number, cp: number, sp: number): number {
  const q = lz / (2 * sp * (-cp * lx + sp * lz));
  return q > 0 && q < 1 ? Math.asin(Math.sqrt(q)) : NaN;
}

/** A θ rule on [0, π/2]: its breakpoints, and sin θ, its log and the weight at each node (ORDER per panel, in order). */
interface ThetaRule {
  br: number[];
  st: Float64Array;
  logSt: Float64Array;
  w: Float64Array;
}

/** The θ rule on the breakpoints `br`, its panels' nodes copied from `base` where it has the same panel. */
function thetaRuleOn(br: readonly number[], base?: ThetaRule): ThetaRule {
  const gl = gaussLegendre(ORDER);
  const panels = br.length - 1;
  const st = new Float64Array(panels * ORDER),
    logSt = new Float64Array(panels * ORDER),
    w = new Float64Array(panels * ORDER);
  for (let p = 0, b = 0; p < panels; p++) {
    const lo = br[p] as number,
      hi = br[p + 1] as number;
    // The base panel starting at lo, if any (both lists are sorted).
    while (base && b < base.br.length && (base.br[b] as number) < lo) b++;
    if (base && base.br[b] === lo && base.br[b + 1] === hi) {
      for (let k = 0; k < ORDER; k++) {
        st[p * ORDER + k] = base.st[b * ORDER + k] as number;
        logSt[p * ORDER + k] = base.logSt[b * ORDER + k] as number;
        w[p * ORDER + k] = base.w[b * ORDER + k] as number;
      }
      continue;
    }
    const mid = (lo + hi) / 2,
      half = (hi - lo) / 2;
    for (let k = 0; k < ORDER; k++) {
      st[p * ORDER + k] = Math.sin(mid + half * (gl.x[k] as number));
      logSt[p * ORDER + k] = Math.log(st[p * ORDER + k] as number);
      w[p * ORDER + k] = half * (gl.w[k] as number);
    }
  }
  return { br: br as number[], st, logSt, w };
}

/** breaks(a, b, c, s, [...kinks, k]) from `br` = breaks(a, b, c, s, kinks): br merged with k's points (no sort). */
function withKink(br: readonly number[], k: number, s: number): number[] {
  const a = br[0] as number,
    b = br[br.length - 1] as number;
  const d1 = s * RATIO,
    d2 = d1 * RATIO,
    d3 = d2 * RATIO;
  // The points breaks pushes for a kink (RATIO^j·s on each side, j = 1 … LEVELS), in increasing order.
  const extra = [k - d1, k - d2, k - d3, k, k + d3, k + d2, k + d1].filter((p) => p >= a && p <= b);
  const out: number[] = [];
  for (let i = 0, j = 0; i < br.length || j < extra.length;) {
    const p =
      j >= extra.length || (i < br.length && (br[i] as number) <= (extra[j] as number))
        ? br[i++]
        : extra[j++];
    if (out.length === 0 || (p as number) > (out[out.length - 1] as number)) out.push(p as number);
  }
  return out;
}

/** The θ rule on [0, π/2] graded on the lobe width w, split at an R·E kink (NaN: none), sharing `base`'s panels. */
function thetaRule(w: number, kink: number, base?: ThetaRule): ThetaRule {
  // Nodes and weights as nodes() lays them out on breaks(0, π/2, π/2, w, [0, kink]); only the panels
  // about the kink differ from the rule without one (base, on breaks(0, π/2, π/2, w, [0])), so the
  // others (and their sines) are copied.
  if (Number.isNaN(kink)) return base ?? thetaRuleOn(breaks(0, Math.PI / 2, Math.PI / 2, w, [0]));
  const br = base ? withKink(base.br, kink, w) : breaks(0, Math.PI / 2, Math.PI / 2, w, [0, kink]);
  return thetaRuleOn(br, base);
}

/** RmsNodes being filled: arrays of a capacity the caller bounds, `count` of their entries used. */
class NodeBuffer {
  w: Float64Array;
  a: Float64Array;
  logNh: Float64Array;
  count = 0;

  constructor(capacity: number) {
    [this.w, this.a, this.logNh] = [0, 1, 2].map(() => new Float64Array(capacity)) as [
      Float64Array,
      Float64Array,
      Float64Array,
    ];
  }

  /** Appends a node. */
  push(w: number, a: number, logNh: number): void {
    this.w[this.count] = w;
    this.a[this.count] = a;
    this.logNh[this.count++] = logNh;
  }

  /** The nodes pushed, as RmsNodes (views of the buffer's arrays). */
  done(): RmsNodes {
    const n = this.count;
    return { w: this.w.subarray(0, n), a: this.a.subarray(0, n), logNh: this.logNh.subarray(0, n) };
  }
}

/** The nodes of ∫ Y² dΩ at [L,E] = leDeg for R.E exponent r, graded on the N.H exponents up to nMax. */
export function rmsNodes(leDeg: number, r: number, nMax: number, nMin = 0): RmsNodes {
  // r is checked by the caller. The nodes are shared over f by bestFactor, which passes the least N.H
  // exponent it uses as nMin: a node where both terms vanish for every n ≥ nMin (R·E^r = 0, and N·H ≤ 0
  // or (N·H)^nMin negligible, below 1e-30) adds nothing to ∫ Y² or its slopes and is left out. With
  // nMin = 0 every node is kept ((N·H)^0 = 1 everywhere).
  const lx = 0 - sinDeg(leDeg),
    lz = cosDeg(leDeg),
    hx = 0 - sinDeg(leDeg / 2),
    hz = cosDeg(leDeg / 2);
  const w = lobeWidth(nMax, r);
  const phiH = (90 - leDeg / 2) * DEG;
  const phiKinks = [phiH + Math.PI / 2, (45 - leDeg / 2) * DEG, (135 - leDeg / 2) * DEG, 0, Math.PI];
  const dropBelow = nMin > 0 ? negligibleBelow(nMin) : -Infinity,
    reCut = r > 0 ? negligibleBelow(r) : -Infinity;
  const px: number[] = [],
    pw: number[] = [];
  nodes(breaks(0, Math.PI, phiH, w, phiKinks), px, pw);
  // θ ∈ [0, π/2] only: Y is even in N_y = cos θ (weights doubled); the pole θ = 0 is N·H = 0. The rows
  // without an R·E kink share one θ rule; a kink adds at most 7 breakpoints, so 7 panels.
  const shared = thetaRule(w, NaN),
    out = new NodeBuffer(px.length * (shared.st.length + 7 * ORDER));
  for (let i = 0; i < px.length; i++) {
    const cp = Math.cos(px[i] as number),
      sp = Math.sin(px[i] as number),
      wp = 2 * (pw[i] as number);
    const kink = reKinkTheta(lx, lz, cp, sp);
    const rule = Number.isNaN(kink) ? shared : thetaRule(w, kink, shared);
    // N·H = sin θ·cos(φ − φ_H) with H = [−sin(a/2), 0, cos(a/2)]: its log is log sin θ (the rule's) plus
    // the meridian's log cos(φ − φ_H), both clamped to 1 (log 0) as N·H is.
    const c = -cp * hx + sp * hz,
      logC = c > 0 ? Math.log(c) : -Infinity;
    for (let j = 0; j < rule.st.length; j++) {
      const st = rule.st[j] as number;
      const nx = -st * cp,
        nz = st * sp;
      // R·E = 2(N·E)(N·L) − L·E with E = [0, 0, 1], clamped to 1. (R·E)^r below 1e-30 is taken as 0, as
      // nhTerm takes (N·H)^n.
      const re = Math.min(1, 2 * nz * (nx * lx + nz * lz) - lz),
        nh = st * c;
      const a = re > reCut ? 255 * clampedPow(re, r) : 0;
      if (a === 0 && nh <= dropBelow) continue;
      const logNh = nh > 0 ? Math.min(0, (rule.logSt[j] as number) + logC) : -Infinity;
      out.push(wp * (rule.w[j] as number) * st, a, logNh);
    }
  }
  return out.done();
}

/** 255·(N·H)^n at a node from its log N·H (0 where negligible, below 1e-30; 1 for n = 0, as clampedPow). */
function nhTerm(logNh: number, n: number, logCut: number): number {
  if (n === 0) return 255;
  return logNh <= logCut ? 0 : 255 * Math.exp(n * logNh);
}

/** √(∫ Y² dΩ / 2π) on the nodes for the N.H exponent n. */
export function rmsOnNodes(q: RmsNodes, n: number): number {
  const logCut = Math.log(negligibleBelow(n));
  let total = 0;
  for (let k = 0; k < q.w.length; k++) {
    const y = (q.a[k] as number) - nhTerm(q.logNh[k] as number, n, logCut);
    total += (q.w[k] as number) * y * y;
  }
  return Math.sqrt(total / (2 * Math.PI));
}

/** S(x) = ∫ Y² dΩ on the nodes for n = r·e^x (x = log f), and its first three derivatives in x. */
export function rmsSlopes(
  q: RmsNodes,
  r: number,
  x: number,
): { s: number; ds: number; d2s: number; d3s: number } {
  // One exp per node: with b = 255(N·H)^n and λ = log N·H, dY/dn = −bλ, d²Y/dn² = −bλ², d³Y/dn³ = −bλ³.
  const n = r * Math.exp(x),
    logCut = Math.log(negligibleBelow(n));
  let s = 0,
    s1 = 0,
    s2 = 0,
    s3 = 0;
  for (let k = 0; k < q.w.length; k++) {
    const w = q.w[k] as number,
      lam = q.logNh[k] as number;
    const b = nhTerm(lam, n, logCut),
      y = (q.a[k] as number) - b;
    s += w * y * y;
    if (b === 0) continue;
    const wbl = 2 * w * b * lam,
      wbl2 = wbl * lam;
    s1 -= wbl * y;
    s2 += wbl2 * (b - y);
    s3 += wbl2 * lam * (3 * b - y);
  }
  // d/dx = n·d/dn: d²/dx² = n²·d²/dn² + n·d/dn, d³/dx³ = n³·d³/dn³ + 3n²·d²/dn² + n·d/dn.
  return { s, ds: n * s1, d2s: n * n * s2 + n * s1, d3s: n * n * n * s3 + 3 * n * n * s2 + n * s1 };
}
