/**
 * The physically based pieces the paper's Hall (1989) quote leads to: Beckmann's D, Schlick's F,
 * Cook–Torrance's G and BRDF, the energy-normalised Phong and Blinn–Phong lobes of modern engines, and a
 * measurement of how closely each of R.E and N.H follows the microfacet lobe. Sources and the
 * normalisation integrals: src/math/NOTES.md ("Physically based lobes").
 */
import { cosDeg, sinDeg } from './angles.ts';
import { hemisphereRule, lobeWidth, negligibleBelow, type HemisphereRule } from './hemisphere.ts';
import { clampedPow } from './models.ts';
import { dot, type ReadonlyVec3 } from './vec3.ts';
import {
  exponent,
  finite,
  finiteVector,
  inRange,
  MAX_SAMPLED_EXPONENT,
  sampledExponents,
} from './validate.ts';
import { ehDot, nhDot } from './vectors.ts';

/** The smallest roughness accepted: α² = 1e−300 is still a normal double, and D's peak 1/(πα²) finite. */
const MIN_ALPHA = 1e-150;

/** Throws unless α is a finite roughness of at least MIN_ALPHA (so α² cannot underflow); returns it. */
function roughness(alpha: number): number {
  if (!(finite('alpha', alpha) >= MIN_ALPHA)) {
    throw new RangeError(`alpha must be at least ${MIN_ALPHA} (α² must not underflow), got ${alpha}`);
  }
  return alpha;
}

/** Beckmann's distribution D(c) = exp((c² − 1)/(α²c²))/(π α² c⁴) for c = N·H > 0, and 0 for c ≤ 0. */
export function beckmannD(nh: number, alpha: number): number {
  // Throws a RangeError naming alpha below 1e−150, where α² underflows (and D would be 0/0).
  finite('nh', nh);
  roughness(alpha);
  if (nh <= 0) return 0;
  const c = Math.min(1, nh);
  // The 1/c⁴ is taken inside the exponential, so a c⁴ that underflows cannot give 0/0 (as the GLSL mirror).
  const c2 = Math.max(c * c, 1e-300),
    a2 = alpha * alpha;
  return Math.exp((c2 - 1) / (a2 * c2) - 2 * Math.log(c2)) / (Math.PI * a2);
}

/** Walter et al. 2007: the Beckmann roughness α = √(2/(n + 2)) matching a Blinn exponent n ≥ 0. */
export function alphaFromBlinnExponent(n: number): number {
  return Math.sqrt(2 / (exponent('n', n) + 2));
}

/** The inverse mapping n = 2/α² − 2 (α in (0, 1] gives n ≥ 0). */
export function blinnExponentFromAlpha(alpha: number): number {
  const a = roughness(alpha);
  return 2 / (a * a) - 2;
}

/** Schlick's Fresnel approximation f0 + (1 − f0)(1 − cos)⁵ (Schlick 1994), cos = E·H clamped to [0, 1]. */
export function schlickFresnel(f0: number, cos: number): number {
  inRange('f0', f0, 0, 1);
  const m = 1 - Math.min(1, Math.max(0, finite('cos', cos)));
  return f0 + (1 - f0) * m * m * m * m * m;
}

/** Cook & Torrance 1982's geometric attenuation min(1, 2(N·H)(N·E)/(E·H), 2(N·H)(N·L)/(E·H)). */
export function cookTorranceG(nh: number, ne: number, nl: number, eh: number): number {
  // 0 where E·H ≤ 0. Throws a RangeError naming a non-finite argument.
  finite('nh', nh);
  finite('ne', ne);
  finite('nl', nl);
  if (!(finite('eh', eh) > 0)) return 0;
  return Math.max(0, Math.min(1, (2 * nh * ne) / eh, (2 * nh * nl) / eh));
}

/** Cook–Torrance's specular BRDF D F G / (4 (N·L)(N·E)) with Beckmann D, for unit vectors L, N, E. */
export function cookTorrance(
  L: ReadonlyVec3,
  N: ReadonlyVec3,
  E: ReadonlyVec3,
  alpha: number,
  f0?: number,
  geometry = true,
): number {
  // F = 1 unless f0 is given (Schlick), G as cookTorranceG unless `geometry` is false. 0 where N·L ≤ 0 or
  // N·E ≤ 0 (outside the BRDF's domain, which includes L = −E, where N·L = −N·E). Throws a RangeError for a
  // bad α or f0, or a vector with a non-finite component (naming L, N or E).
  finiteVector('L', L);
  finiteVector('N', N);
  finiteVector('E', E);
  roughness(alpha);
  if (f0 !== undefined) inRange('f0', f0, 0, 1);
  const nl = dot(N, L),
    ne = dot(N, E);
  if (!(nl > 0 && ne > 0)) return 0;
  const nh = nhDot(L, N, E);
  const eh = ehDot(L, E);
  const F = f0 === undefined ? 1 : schlickFresnel(f0, eh);
  const G = geometry ? cookTorranceG(nh, ne, nl, eh) : 1;
  return (beckmannD(nh, alpha) * F * G) / (4 * nl * ne);
}

/** Lewis 1994's energy-conserving ("modified") Phong BRDF (r + 2)/(2π)·max(R·E, 0)^r. */
export function normalizedPhong(re: number, r: number): number {
  finite('re', re);
  return ((exponent('r', r) + 2) / (2 * Math.PI)) * clampedPow(Math.min(1, re), r);
}

/** Which normalisation of Blinn–Phong: microfacet D, exact BRDF (Giesen 2009), or (n + 8)/(8π) (RTR3). */
export type BlinnPhongNormalization = 'ndf' | 'brdf' | 'brdf-approx';

/** The factor k of k·(N·H)^n for each normalisation (see the module comment for which integral is 1). */
export function blinnPhongNormalization(n: number, kind: BlinnPhongNormalization = 'ndf'): number {
  exponent('n', n);
  if (kind === 'ndf') return (n + 2) / (2 * Math.PI);
  if (kind === 'brdf') return ((n + 2) * (n + 4)) / (8 * Math.PI * (Math.pow(2, -n / 2) + n));
  if (kind === 'brdf-approx') return (n + 8) / (8 * Math.PI);
  throw new RangeError(`kind must be 'ndf', 'brdf' or 'brdf-approx', got ${String(kind)}`);
}

/** Normalised Blinn–Phong k·max(N·H, 0)^n with k from blinnPhongNormalization(n, kind). */
export function normalizedBlinnPhong(nh: number, n: number, kind: BlinnPhongNormalization = 'ndf'): number {
  finite('nh', nh);
  return blinnPhongNormalization(n, kind) * clampedPow(Math.min(1, nh), n);
}

/** three.js r187's BRDF_BlinnPhong (MeshPhongMaterial's specular): F_Schlick(f0, 1, E·H)·D_BlinnPhong/4. */
export function threeJsBlinnPhong(nh: number, eh: number, n: number, f0: number): number {
  // D_BlinnPhong = (n/2 + 1)/π·(N·H)^n, F with Epic's fit 2^((−5.55473 c − 6.98316) c) for (1 − c)⁵. N·H and
  // E·H are clamped to [0, 1] as three.js's saturate does.
  inRange('f0', f0, 0, 1);
  exponent('n', n);
  const c = Math.min(1, Math.max(0, finite('eh', eh)));
  const fr = Math.pow(2, (-5.55473 * c - 6.98316) * c);
  const F = f0 * (1 - fr) + fr;
  const D = ((n * 0.5 + 1) / Math.PI) * clampedPow(Math.min(1, finite('nh', nh)), n);
  return F * 0.25 * D;
}

/** The reference lobe of `compareToReference`. */
export type ReferenceLobe = 'beckmann' | 'cookTorrance';

/** Options of `compareToReference`. */
export interface ReferenceOptions {
  leDeg: number;
  r: number;
  f?: number;
  /** 'beckmann' (D alone, the default) or 'cookTorrance' (D·G/(4 N·E): the reflected radiance's shape). */
  reference?: ReferenceLobe;
  /** Zero all three lobes where N·L ≤ 0 (Cook–Torrance is zero there anyway). */
  cutoff?: boolean;
}

/** How far a peak-normalised lobe is from the peak-normalised reference. */
export interface LobeDistance {
  /** √(∫ (lobe − ref)² dΩ / 2π) over the hemisphere of normals. */
  rms: number;
  /** √(∫ (lobe − ref)² dΩ / ∫ ref² dΩ): the RMS relative to the reference's own size. */
  relL2: number;
  /** The largest |lobe − ref| over the quadrature's nodes. */
  maxAbs: number;
}

/** The comparison: the roughness used, each lobe's distance, which is closer and by what factor. */
export interface ReferenceComparison {
  n: number;
  alpha: number;
  re: LobeDistance;
  nh: LobeDistance;
  closer: 're' | 'nh';
  /** re.relL2 / nh.relL2: above 1 when N·H is the closer. */
  ratio: number;
}

/** Running sums of (lobe − ref)² and |lobe − ref| for the two lobes, and ∫ ref². */
interface Sums {
  re2: number;
  nh2: number;
  ref2: number;
  reMax: number;
  nhMax: number;
}

/** Accumulates the three lobes over the rule (paper's frame, eye and light at infinity). */
function accumulate(rule: HemisphereRule, o: Required<ReferenceOptions>, alpha: number): Sums {
  const n = o.f * o.r;
  const lx = 0 - sinDeg(o.leDeg),
    lz = cosDeg(o.leDeg),
    hx = 0 - sinDeg(o.leDeg / 2),
    hz = cosDeg(o.leDeg / 2),
    eh = hz;
  const ct = o.reference === 'cookTorrance';
  const peak = beckmannD(1, alpha);
  // Below both cuts every lobe is under 1e-30 (Beckmann falls faster than c^n: ≈ c^{n−2} near 1 and
  // exp(−(n + 2)/(2c²)) near 0), so the sample adds nothing.
  const reCut = negligibleBelow(o.r),
    nhCut = negligibleBelow(n);
  const s: Sums = { re2: 0, nh2: 0, ref2: 0, reMax: 0, nhMax: 0 };
  const { cosPhi, sinPhi, wPhi, sinTheta, wTheta } = rule;
  for (let i = 0; i < cosPhi.length; i++) {
    for (let j = 0; j < sinTheta.length; j++) {
      const st = sinTheta[j] as number;
      const nx = -st * (cosPhi[i] as number),
        nz = st * (sinPhi[i] as number);
      const nl = nx * lx + nz * lz,
        re = Math.min(1, 2 * nz * nl - lz),
        nh = Math.min(1, nx * hx + nz * hz);
      if (re <= reCut && nh <= nhCut) continue;
      const off = o.cutoff && nl <= 0;
      const pRe = off ? 0 : clampedPow(re, o.r),
        pNh = off ? 0 : clampedPow(nh, n);
      let ref = off || nh <= 0 ? 0 : beckmannD(nh, alpha) / peak;
      // Cook–Torrance radiance shape D·G/(4 N·E) (F is constant: E·H = cos([L,E]/2) for every N), over its
      // value at N = H, where G = 1 and N·E = E·H.
      if (ct) ref = nl > 0 && nz > 0 ? (ref * cookTorranceG(nh, nz, nl, eh) * eh) / nz : 0;
      const w = (wPhi[i] as number) * (wTheta[j] as number);
      const dRe = pRe - ref,
        dNh = pNh - ref;
      s.re2 += w * dRe * dRe;
      s.nh2 += w * dNh * dNh;
      s.ref2 += w * ref * ref;
      if (Math.abs(dRe) > s.reMax) s.reMax = Math.abs(dRe);
      if (Math.abs(dNh) > s.nhMax) s.nhMax = Math.abs(dNh);
    }
  }
  return s;
}

/** Hall 1989 as the paper quotes it: the shapes of the R.E and N.H lobes against a Beckmann lobe. */
export function compareToReference(options: ReferenceOptions): ReferenceComparison {
  // The lobes (R·E)^r and (N·H)^{fr} are compared with a Beckmann lobe of matching exponent n = f·r (α =
  // √(2/(n + 2))) over the hemisphere of normals of the paper's frame (eye and light at infinity), each
  // normalised to 1 at N = H, weighted by solid angle (graded Gauss–Legendre, hemisphere.ts). The reference
  // is D(N·H)/D(1) ('beckmann'), or the Cook–Torrance radiance D·G/(4 N·E) over its value at N = H
  // ('cookTorrance'; [L,E] < 180°, since N·E = 0 at N = H there). Throws a RangeError for bad options, r = 0
  // (no lobe), or [L,E] = 180° with the cut-off (no normal is lit: every lobe is 0).
  const o: Required<ReferenceOptions> = {
    leDeg: inRange('le', options.leDeg, 0, 180),
    r: inRange('r', options.r, 0, MAX_SAMPLED_EXPONENT),
    f: exponent('f', options.f ?? 4),
    reference: options.reference ?? 'beckmann',
    cutoff: options.cutoff ?? false,
  };
  if (o.reference !== 'beckmann' && o.reference !== 'cookTorrance') {
    throw new RangeError(`reference must be 'beckmann' or 'cookTorrance', got ${String(o.reference)}`);
  }
  if (o.reference === 'cookTorrance' && o.leDeg === 180) {
    throw new RangeError('le must be below 180 for the cookTorrance reference, got 180');
  }
  // N·L = −N·E ≤ 0 for every normal at 180°: the cut-off zeroes all three lobes, and relL2 would be 0/0.
  if (o.cutoff && o.leDeg === 180) {
    throw new RangeError('le must be below 180 with the cut-off, which zeroes every lobe there, got 180');
  }
  const n = sampledExponents(o.r, o.f);
  if (!(n > 0)) throw new RangeError(`f·r must be above 0 for a lobe, got ${n}`);
  const alpha = alphaFromBlinnExponent(n);
  const rule = hemisphereRule(90 - o.leDeg / 2, lobeWidth(n, o.r), 16, true);
  const s = accumulate(rule, o, alpha);
  const dist = (sq: number, max: number): LobeDistance => ({
    rms: Math.sqrt(sq / (2 * Math.PI)),
    relL2: Math.sqrt(sq / s.ref2),
    maxAbs: max,
  });
  const reD = dist(s.re2, s.reMax),
    nhD = dist(s.nh2, s.nhMax);
  return {
    n,
    alpha,
    re: reD,
    nh: nhD,
    closer: reD.relL2 <= nhD.relL2 ? 're' : 'nh',
    ratio: reD.relL2 / nhD.relL2,
  };
}
