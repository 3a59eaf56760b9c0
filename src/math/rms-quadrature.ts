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
import { compositeRule, lobeWidth, negligibleBelow } from './hemisphere.ts';
import { halfSteps, stepPow } from './models.ts';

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

/**
 * The quadrature's nodes for one [L,E] and r: weight (dΩ and the doubling included), 255·(R·E)^r, and
 * log N·H (−Infinity where N·H ≤ 0); and, since N·H = sin θ·cos(φ − φ_H), each node's meridian and its θ
 * in the shared rule (−1 for a kink's own node) with the logs of both factors, so that (N·H)^n costs one
 * exp per meridian and per θ of the shared rule, and one per node of a kink's rule (rmsSlopes).
 */
export interface RmsNodes {
  w: Float64Array;
  a: Float64Array;
  logNh: Float64Array;
  /** Each node's meridian, an index of logC. */
  row: Int32Array;
  /** Each node's θ as an index of logSt, or −1 for a node of a kink's own rule. */
  theta: Int32Array;
  /** log cos(φ − φ_H) on each meridian (−Infinity where ≤ 0). */
  logC: Float64Array;
  /** log sin θ at each node of the shared θ rule. */
  logSt: Float64Array;
}

/** The θ in (0, π/2) where R·E = 0 on the meridian at φ (R·E = 2 sin²θ sin φ·A − cos a), or NaN if none. */
function reKinkTheta(lx: number, lz: number, cp: number, sp: number): number {
  const q = lz / (2 * sp * (-cp * lx + sp * lz));
  return q > 0 && q < 1 ? Math.asin(Math.sqrt(q)) : NaN;
}

/**
 * A θ rule: its breakpoints, and sin θ and the weight at each node (ORDER per panel, in order), and log sin θ
 * for a rule many meridians share (null for a kink's rule, used by one meridian, where pushRow takes the log
 * of only the nodes it keeps with N·H > 0).
 */
interface ThetaRule {
  br: number[];
  st: Float64Array;
  logSt: Float64Array | null;
  w: Float64Array;
}

/** The θ rule on the breakpoints `br` (compositeRule's), with sin θ at each node and, if `shared`, its log. */
function thetaRuleOn(br: readonly number[], shared: boolean): ThetaRule {
  const { x: st, w } = compositeRule(br, ORDER);
  for (let j = 0; j < st.length; j++) st[j] = Math.sin(st[j] as number);
  let logSt: Float64Array | null = null;
  if (shared) {
    logSt = new Float64Array(st.length);
    for (let j = 0; j < st.length; j++) logSt[j] = Math.log(st[j] as number);
  }
  return { br: br as number[], st, logSt, w };
}

/**
 * The θ rule on breaks(0, π/2, π/2, s, [0, k]) as three parts: the shared rule's (breaks(0, π/2, π/2, s,
 * [0])) panels before `from` and from `to` on, and between them `local`, the panels a kink at k splits.
 */
interface KinkedRule {
  from: number;
  to: number;
  local: ThetaRule;
}

/** The panels of `shared` that a kink at θ = k (in (0, π/2)) splits, and the rule on them split there. */
function kinkedRule(shared: ThetaRule, k: number, s: number): KinkedRule {
  const br = shared.br;
  const a = br[0] as number,
    b = br[br.length - 1] as number;
  const d1 = s * RATIO,
    d2 = d1 * RATIO,
    d3 = d2 * RATIO;
  // The points breaks pushes for a kink (RATIO^j·s on each side, j = 1 … LEVELS), in increasing order;
  // the shared panels they fall in, from the last breakpoint at or below the first to the first at or
  // above the last, are merged with them.
  const extra = [k - d1, k - d2, k - d3, k, k + d3, k + d2, k + d1].filter((p) => p >= a && p <= b);
  let from = 0;
  while ((br[from + 1] as number) <= (extra[0] as number)) from++;
  let to = from;
  while ((br[to] as number) < (extra[extra.length - 1] as number)) to++;
  const merged: number[] = [];
  for (let i = from, j = 0; i <= to || j < extra.length;) {
    const p =
      j >= extra.length || (i <= to && (br[i] as number) <= (extra[j] as number)) ? br[i++] : extra[j++];
    if (merged.length === 0 || (p as number) > (merged[merged.length - 1] as number))
      merged.push(p as number);
  }
  return { from, to, local: thetaRuleOn(merged, false) };
}

/** RmsNodes being filled: arrays of a capacity the caller bounds, `count` of their entries used. */
class NodeBuffer {
  w: Float64Array;
  a: Float64Array;
  logNh: Float64Array;
  row: Int32Array;
  theta: Int32Array;
  count = 0;

  constructor(capacity: number) {
    [this.w, this.a, this.logNh] = [0, 1, 2].map(() => new Float64Array(capacity)) as [
      Float64Array,
      Float64Array,
      Float64Array,
    ];
    this.row = new Int32Array(capacity);
    this.theta = new Int32Array(capacity);
  }

  /** The nodes pushed, as RmsNodes (views of the buffer's arrays), with the logs of N·H's two factors. */
  done(logC: Float64Array, logSt: Float64Array): RmsNodes {
    const n = this.count;
    return {
      w: this.w.subarray(0, n),
      a: this.a.subarray(0, n),
      logNh: this.logNh.subarray(0, n),
      row: this.row.subarray(0, n),
      theta: this.theta.subarray(0, n),
      logC,
      logSt,
    };
  }
}

/** One meridian φ of rmsNodes: cos φ, sin φ, its weight, N·H / sin θ and its log, and the constants. */
interface Row {
  i: number;
  cp: number;
  sp: number;
  wp: number;
  c: number;
  logC: number;
  lx: number;
  lz: number;
  r: number;
  /** halfSteps(r): 2r when r is a multiple of ½ (all the controls allow), else 0. */
  twoR: number;
  reCut: number;
  dropBelow: number;
}

/** Appends the nodes j0 … j1 − 1 of the θ rule on the meridian `row` to out. */
function pushRow(out: NodeBuffer, row: Row, rule: ThetaRule, j0: number, j1: number): void {
  const { i, cp, sp, wp, c, logC, lx, lz, r, twoR, reCut, dropBelow } = row;
  const { st: sts, w: ws, logSt } = rule,
    { w: outW, a: outA, logNh: outLogNh, row: outRow, theta: outTheta } = out;
  let count = out.count;
  for (let j = j0; j < j1; j++) {
    const st = sts[j] as number;
    const nx = -st * cp,
      nz = st * sp;
    // R·E = 2(N·E)(N·L) − L·E with E = [0, 0, 1], clamped to 1. (R·E)^r below 1e-30 is taken as 0, as
    // rmsSlopes takes (N·H)^n.
    const re = Math.min(1, 2 * nz * (nx * lx + nz * lz) - lz),
      nh = st * c;
    const a = re > reCut ? 255 * stepPow(re, r, twoR) : 0;
    if (a === 0 && nh <= dropBelow) continue;
    outW[count] = wp * (ws[j] as number) * st;
    outA[count] = a;
    outRow[count] = i;
    outTheta[count] = logSt ? j : -1;
    outLogNh[count++] =
      nh > 0 ? Math.min(0, (logSt ? (logSt[j] as number) : Math.log(st)) + logC) : -Infinity;
  }
  out.count = count;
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
  const { x: px, w: pw } = compositeRule(breaks(0, Math.PI, phiH, w, phiKinks), ORDER);
  // θ ∈ [0, π/2] only: Y is even in N_y = cos θ (weights doubled); the pole θ = 0 is N·H = 0. The rows
  // without an R·E kink share one θ rule; a kink adds at most 7 breakpoints, so 7 panels.
  const shared = thetaRuleOn(breaks(0, Math.PI / 2, Math.PI / 2, w, [0]), true),
    out = new NodeBuffer(px.length * (shared.st.length + 7 * ORDER));
  // r in steps of ½ (all the controls allow) takes its power by squaring; any other r clampedPow's.
  const twoR = halfSteps(r);
  const row: Row = { i: 0, cp: 0, sp: 0, wp: 0, c: 0, logC: 0, lx, lz, r, twoR, reCut, dropBelow };
  const logC = new Float64Array(px.length);
  for (let i = 0; i < px.length; i++) {
    row.i = i;
    row.cp = Math.cos(px[i] as number);
    row.sp = Math.sin(px[i] as number);
    row.wp = 2 * (pw[i] as number);
    // N·H = sin θ·cos(φ − φ_H) with H = [−sin(a/2), 0, cos(a/2)]: its log is log sin θ (the rule's) plus
    // the meridian's log cos(φ − φ_H), both clamped to 1 (log 0) as N·H is.
    row.c = -row.cp * hx + row.sp * hz;
    row.logC = logC[i] = row.c > 0 ? Math.log(row.c) : -Infinity;
    const kink = reKinkTheta(lx, lz, row.cp, row.sp);
    if (Number.isNaN(kink)) {
      pushRow(out, row, shared, 0, shared.st.length);
      continue;
    }
    // A kinked row: the shared panels before the kink's, the kink's own, the shared ones after.
    const { from, to, local } = kinkedRule(shared, kink, w);
    pushRow(out, row, shared, 0, from * ORDER);
    pushRow(out, row, local, 0, local.st.length);
    pushRow(out, row, shared, to * ORDER, shared.st.length);
  }
  return out.done(logC, shared.logSt as Float64Array);
}

/** scale·exp(n·x) for each x of xs. */
function expTimes(xs: Float64Array, n: number, scale = 1): Float64Array {
  const out = new Float64Array(xs.length);
  for (let k = 0; k < xs.length; k++) out[k] = scale * Math.exp(n * (xs[k] as number));
  return out;
}

/** √(∫ Y² dΩ / 2π) on the nodes for the N.H exponent n (rmsSlopes' S; for n = 0, (N·H)^0 = 1 everywhere). */
export function rmsOnNodes(q: RmsNodes, n: number): number {
  let total = 0;
  if (n > 0) total = rmsSlopes(q, n).s;
  else for (let k = 0; k < q.w.length; k++) total += (q.w[k] as number) * ((q.a[k] as number) - 255) ** 2;
  return Math.sqrt(total / (2 * Math.PI));
}

/** S = ∫ Y² dΩ on the nodes for the N.H exponent n > 0, and its first three derivatives in log n (= in log f). */
export function rmsSlopes(q: RmsNodes, n: number): { s: number; ds: number; d2s: number; d3s: number } {
  // With b = 255(N·H)^n and λ = log N·H, dY/dn = −bλ, d²Y/dn² = −bλ², d³Y/dn³ = −bλ³; b is taken as 0
  // where negligible (below 1e-30). On the shared θ rule b is a product, (sin θ)^n·255cos^n(φ − φ_H), one
  // exp per θ and per meridian; a kink's node takes its own exp (together a third faster than an exp per
  // node, and within 1e-13 of it).
  const logCut = Math.log(negligibleBelow(n));
  const { w: ws, a: as, logNh, row, theta } = q;
  const powSt = expTimes(q.logSt, n),
    powC = expTimes(q.logC, n, 255);
  let s = 0,
    s1 = 0,
    s2 = 0,
    s3 = 0;
  for (let k = 0; k < ws.length; k++) {
    const w = ws[k] as number,
      a = as[k] as number,
      lam = logNh[k] as number;
    if (lam <= logCut) {
      s += w * a * a;
      continue;
    }
    const t = theta[k] as number;
    // λ = 0 where N·H was clamped to 1: the term is 255 (the product could round above it).
    const b =
        lam === 0
          ? 255
          : t >= 0
            ? (powSt[t] as number) * (powC[row[k] as number] as number)
            : 255 * Math.exp(n * lam),
      y = a - b;
    s += w * y * y;
    const wbl = 2 * w * b * lam,
      wbl2 = wbl * lam;
    s1 -= wbl * y;
    s2 += wbl2 * (b - y);
    s3 += wbl2 * lam * (3 * b - y);
  }
  // With x = log n, d/dx = n·d/dn: d²/dx² = n²·d²/dn² + n·d/dn, d³/dx³ = n³·d³/dn³ + 3n²·d²/dn² + n·d/dn.
  return { s, ds: n * s1, d2s: n * n * s2 + n * s1, d3s: n * n * n * s3 + 3 * n * n * s2 + n * s1 };
}
