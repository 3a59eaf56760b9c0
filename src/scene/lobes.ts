/**
 * The lab's `lobe` setting ("Against a physical reference"): which three models the spheres
 * show, the exposure of the physically based ones, their titles and captions, and each model's value at
 * a point, computed by the math module (src/math/physical-lobes.ts) for the readout.
 *
 * The paper's models are pixel values 255·(R·E)^r and 255·(N·H)^n. The others are BRDFs f_r (sr⁻¹), whose
 * normalised peaks exceed 1 and grow with the exponent, so they are shown as what an engine draws: the
 * radiance f_r·max(N·L, 0)·E of a white light of irradiance E (at normal incidence; a point light has
 * no fall-off, as in the paper), with one exposure E for all of them, 255 = radiance 1, clipped above.
 */
import {
  alphaFromBlinnExponent,
  blinnPhongNormalization,
  cookTorrance,
  EYE,
  halfVectorInFrame,
  lightInFrame,
  normalizedBlinnPhong,
  normalizedPhong,
  threeJsBlinnPhong,
  type Vec3,
} from '../math/index.ts';
import type { State } from '../state/params.ts';
import type { Model } from '../shaders/specular-uniforms.ts';

/** A value of the lab's `lobe` setting. */
export type Lobe = State['lobe'];

/** What one of the lab's spheres draws: a model of the sphere material, or three.js's MeshPhongMaterial. */
export type Panel = Model | 'meshPhong';

/** A panel drawn from reference.ts's lobes (radiance), not one of the paper's pixel models. */
export type PhysicalPanel = Exclude<Panel, 're' | 'nh' | 'error'>;

/** Whether a panel draws one of reference.ts's lobes rather than the paper's (R·E)^r, (N·H)^n or error. */
export function isPhysical(p: Panel): p is PhysicalPanel {
  return p !== 're' && p !== 'nh' && p !== 'error';
}

/** The three spheres of each setting, left to right. */
export const LOBE_PANELS: Readonly<Record<Lobe, readonly [Panel, Panel, Panel]>> = {
  paper: ['re', 'nh', 'error'],
  normalized: ['phongNorm', 'blinnExact', 'blinnApprox'],
  three: ['meshPhong', 'blinnExact', 'threeMinusExact'],
  beckmann: ['phongNorm', 'blinnExact', 'cookTorrance'],
};

/** Whether a panel shows a signed difference in the error's colours (the legend is then shown). */
export function isDifference(p: Panel): boolean {
  return p === 'error' || p === 'threeMinusExact';
}

/** The largest peak k of Lewis 1994's, Giesen 2009's and RTR3's normalised lobes (n = f·r); exposure 1/k. */
export function peakOfNormalizedLobes(r: number, f: number): number {
  const n = f * r;
  return Math.max(
    normalizedPhong(1, r),
    blinnPhongNormalization(n, 'brdf'),
    blinnPhongNormalization(n, 'brdf-approx'),
  );
}

/** One point of a sphere as the shaders light it: the vectors and the dot products the models read. */
export interface LitPoint {
  L: Vec3;
  N: Vec3;
  E: Vec3;
  nl: number;
  re: number;
  nh: number;
  /** E·H, the half angle's cosine (three.js's Fresnel reads it). */
  eh: number;
}

/** A physically based panel's value at a point: its BRDF (or difference) and its pixel. */
export interface PanelReading {
  /** f_r in sr⁻¹ (for threeMinusExact, three.js's minus the exact one). */
  brdf: number;
  /** The pixel level the sphere shows: 255·min(1, E·f_r·N·L), or for a difference 255·E·Δf_r·N·L. */
  pixel: number;
}

/** Reference.ts: the BRDF a physically based panel draws at point p, with n = f·r. */
function panelBrdf(panel: PhysicalPanel, p: LitPoint, r: number, f: number): number {
  const n = f * r;
  switch (panel) {
    case 'phongNorm':
      return normalizedPhong(p.re, r);
    case 'blinnExact':
      return normalizedBlinnPhong(p.nh, n, 'brdf');
    case 'blinnApprox':
      return normalizedBlinnPhong(p.nh, n, 'brdf-approx');
    case 'meshPhong':
      return threeJsBlinnPhong(p.nh, p.eh, n, 1);
    case 'threeMinusExact':
      return threeJsBlinnPhong(p.nh, p.eh, n, 1) - normalizedBlinnPhong(p.nh, n, 'brdf');
    case 'cookTorrance':
      return cookTorrance(p.L, p.N, p.E, alphaFromBlinnExponent(n));
  }
}

/** The reading of a physically based panel at p under exposure E (the chunk specular-colour's MODEL 3+). */
export function panelReading(
  panel: PhysicalPanel,
  p: LitPoint,
  r: number,
  f: number,
  exposure: number,
): PanelReading {
  const brdf = panelBrdf(panel, p, r, f);
  const radiance = exposure * brdf * Math.max(p.nl, 0);
  return { brdf, pixel: 255 * (isDifference(panel) ? radiance : Math.min(1, radiance)) };
}

/** Each panel's name in the readout. */
export const PANEL_NAMES: Readonly<Record<PhysicalPanel, string>> = {
  phongNorm: 'Phong (r+2)/2π',
  blinnExact: 'Blinn–Phong exact',
  blinnApprox: 'Blinn–Phong (n+8)/8π',
  meshPhong: 'three.js',
  threeMinusExact: 'three.js − exact',
  cookTorrance: 'Cook–Torrance',
};

/** Rounds for a title: at most 4 decimals, no trailing zeros. */
const num = (v: number, digits = 4) => String(+v.toFixed(digits));

/** The title over a panel's sphere for a state. */
export function panelTitle(panel: Panel, s: Pick<State, 'r' | 'f'>): string {
  const n = num(s.f * s.r);
  switch (panel) {
    case 're':
      return `R.E: (R·E)^r, r = ${s.r}`;
    case 'nh':
      return `N.H: (N·H)^n, n = f·r = ${n}`;
    case 'error':
      return 'signed error R.E − N.H';
    case 'phongNorm':
      return `Phong (r+2)/2π: ${num(normalizedPhong(1, s.r), 3)}·(R·E)^${s.r}`;
    case 'blinnExact':
      return `Blinn–Phong exact: ${num(blinnPhongNormalization(s.f * s.r, 'brdf'), 3)}·(N·H)^${n}`;
    case 'blinnApprox':
      return `Blinn–Phong (n+8)/8π: ${num(blinnPhongNormalization(s.f * s.r, 'brdf-approx'), 3)}·(N·H)^${n}`;
    case 'meshPhong':
      return `three.js MeshPhongMaterial, n = ${n}`;
    case 'threeMinusExact':
      return 'three.js − exact (signed)';
    case 'cookTorrance':
      return `Cook–Torrance, Beckmann α = ${num(alphaFromBlinnExponent(s.f * s.r), 3)}`;
  }
}

/** The caption under the spheres for a setting (null for the paper's, which the error legend explains). */
export function lobeCaption(lobe: Lobe, s: Pick<State, 'le' | 'r' | 'f'>): string | null {
  if (lobe === 'paper') return null;
  const n = s.f * s.r,
    k = peakOfNormalizedLobes(s.r, s.f);
  const exact = blinnPhongNormalization(n, 'brdf');
  const scale =
    `Radiance, not the paper’s pixel: each sphere shows f_r·(N·L)·E for a white light of irradiance ` +
    `E = 1/k = ${num(1 / k)}, where k = ${num(k, 3)} sr⁻¹ is the largest peak of the normalised lobes at ` +
    `r = ${s.r}, n = ${num(n)}; 255 is a radiance of 1 on all three spheres, clipped above. N·L is in the ` +
    'radiance, so the N·L cut-off changes nothing here. ';
  switch (lobe) {
    case 'normalized': {
      const over = (100 * (blinnPhongNormalization(n, 'brdf-approx') / exact - 1)).toFixed(1);
      return (
        scale +
        'Each lobe is scaled to reflect all the light it receives when lit and seen from straight above ' +
        '(albedo 1 for E = N): Phong by (r + 2)/2π (Lewis 1994), Blinn–Phong exactly (Giesen 2009) and by ' +
        `Real-Time Rendering’s (n + 8)/8π, ${over}% brighter than exact at this n.`
      );
    }
    case 'three': {
      const ratio = threeJsBlinnPhong(1, 1, n, 1) / exact;
      return (
        scale +
        'Left: three.js r187’s own MeshPhongMaterial (colour black, specular white, shininess n, no ambient), ' +
        'lit by the same light. It draws F·¼·(n + 2)/2π·(N·H)^n·(N·L), where F is Schlick’s Fresnel ' +
        'from f0 = the specular colour, so white gives F = 1 at every angle, and ¼ stands for G/(4(N·L)(N·E)) ' +
        'with the implicit G = (N·L)(N·E). That is the exact normalisation (middle) times ' +
        `(n + 2^(−n/2))/(n + 4) = ${num(ratio, 3)}; the right sphere shows the difference.`
      );
    }
    case 'beckmann': {
      const alpha = alphaFromBlinnExponent(n);
      // The peak N = H of the paper's frame (directional light, distant eye); N·E = 0 there at 180°.
      const ct = cookTorrance(lightInFrame([0, 0, 0], s.le), halfVectorInFrame([0, 0, 0], s.le), EYE, alpha);
      const peak =
        s.le < 180
          ? ` Its 1/(4(N·L)(N·E)) brightens the highlight as the light moves round from the eye: at N = H ` +
            `it is ${num(ct / exact, 2)}× the exact Blinn–Phong lobe here (directional light, distant eye).`
          : '';
      return (
        scale +
        'Right: a physical reference, Cook–Torrance D·G/(4(N·L)(N·E)) with Beckmann’s distribution D for ' +
        `α = √(2/(n + 2)) = ${num(alpha, 3)} (Walter et al. 2007: the peak of the normalised Blinn–Phong ` +
        'distribution), Cook–Torrance’s G and F = 1, beside the normalised R.E (left) and N.H (middle) lobes.' +
        peak
      );
    }
  }
}

/** The error legend's caption for three.js's difference from the exact normalisation (Giesen 2009). */
export const THREE_DIFFERENCE_CAPTION =
  'Signed difference 255·E·(three.js − exact)·(N·L) in pixel levels: red where three.js is brighter, ' +
  'blue where the exact normalisation is.';
