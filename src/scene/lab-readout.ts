/**
 * The lab's readout of one pixel: N in the paper's frame, φ, θ, ρ, ν, R·E, N·H, both pixel values and
 * their difference, all computed by the math module from the light and eye at that point of the sphere;
 * for the physically based lobes (lobes.ts), N·L and each displayed model's BRDF and pixel instead.
 */
import { acosDeg, rhoDeg, toPaperFrame, type Vec3 } from '../math/index.ts';
import { fmt } from '../ui/format.ts';
import type { SpecularSettings } from '../shaders/specular-uniforms.ts';
import {
  isPhysical,
  LOBE_PANELS,
  panelReading,
  PANEL_NAMES,
  type LitPoint,
  type Lobe,
  type Panel,
  type PanelReading,
} from './lobes.ts';
import { litPoint, paperPixels } from './lit-point.ts';
import type { SphereHit } from './sphere-hit.ts';

/** What the readout shows for one pixel. */
export interface PixelValues {
  normal: Vec3;
  phiDeg: number;
  thetaDeg: number;
  rhoDeg: number;
  nuDeg: number;
  re: number;
  nh: number;
  rePixel: number;
  nhPixel: number;
  error: number;
}

/** A lit point's readout values: its normal in the paper's frame, its angles and the paper's pixels. */
function valuesAt(p: LitPoint, s: SpecularSettings): PixelValues {
  const frame = toPaperFrame(p.L, p.N, p.E);
  return {
    normal: frame.normal,
    phiDeg: frame.phiDeg,
    thetaDeg: frame.thetaDeg,
    rhoDeg: rhoDeg(p.L, p.N, p.E),
    nuDeg: acosDeg(p.nh),
    re: p.re,
    nh: p.nh,
    ...paperPixels(p, s),
  };
}

/** The pixel at `hit` lit as the shaders light it, with the paper's two models and their difference. */
export function pixelValues(hit: SphereHit, s: SpecularSettings): PixelValues {
  return valuesAt(litPoint(hit.P, hit.P, hit.E, s), s);
}

/** What the readout shows for one pixel of the lab: the paper's values, N·L and each lobe's reading. */
export interface LabValues extends PixelValues {
  nl: number;
  readings: Partial<Record<Panel, PanelReading>>;
}

/** The lab's values at `hit` for a lobe setting under `exposure` (lobes.ts), from the math module. */
export function labValues(hit: SphereHit, s: SpecularSettings, lobe: Lobe, exposure: number): LabValues {
  const p = litPoint(hit.P, hit.P, hit.E, s);
  const readings: Partial<Record<Panel, PanelReading>> = {};
  for (const panel of LOBE_PANELS[lobe].filter(isPhysical))
    readings[panel] = panelReading(panel, p, s.r, s.f, exposure);
  return { ...valuesAt(p, s), nl: p.nl, readings };
}

/** A row of the readout: its label and how it shows a pixel's values. */
export type ReadoutRow = readonly [string, (v: LabValues) => string];

/** A signed number with its sign. */
const signed = (v: number, digits: number) => (Number(v.toFixed(digits)) > 0 ? '+' : '') + fmt(v, digits);

const GEOMETRY_ROWS: readonly ReadoutRow[] = [
  ['N (paper frame)', (v) => `[${v.normal.map((c) => fmt(c, 3)).join(', ')}]`],
  ['φ, θ', (v) => `${fmt(v.phiDeg, 1)}°, ${fmt(v.thetaDeg, 1)}°`],
  ['ρ = [R, E]', (v) => `${fmt(v.rhoDeg, 2)}°`],
  ['ν = [N, H]', (v) => `${fmt(v.nuDeg, 2)}°`],
  ['R·E', (v) => fmt(v.re, 4)],
  ['N·H', (v) => fmt(v.nh, 4)],
];

const PAPER_ROWS: readonly ReadoutRow[] = [
  ['R.E pixel', (v) => fmt(v.rePixel, 2)],
  ['N.H pixel', (v) => fmt(v.nhPixel, 2)],
  ['difference', (v) => signed(v.error, 2)],
];

/** The readout's rows for a lobe setting: the paper's pixels, or N·L and each model's f_r → pixel. */
export function readoutRows(lobe: Lobe): readonly ReadoutRow[] {
  if (lobe === 'paper') return [...GEOMETRY_ROWS, ...PAPER_ROWS];
  const panels: readonly ReadoutRow[] = LOBE_PANELS[lobe].filter(isPhysical).map((panel): ReadoutRow => {
    const reading = (v: LabValues) => v.readings[panel] ?? { brdf: 0, pixel: 0 };
    if (panel === 'threeMinusExact')
      return [PANEL_NAMES[panel], (v) => `${signed(reading(v).pixel, 2)} levels`];
    return [PANEL_NAMES[panel], (v) => `${fmt(reading(v).brdf, 4)} sr⁻¹ → ${fmt(reading(v).pixel, 2)}`];
  });
  return [...GEOMETRY_ROWS, ['N·L', (v) => fmt(v.nl, 4)], ...panels];
}

/** The readout element for `rows` and the function that shows a pixel's values in it (null: nothing). */
export function createReadout(rows: readonly ReadoutRow[]): {
  element: HTMLElement;
  show(v: LabValues | null): void;
} {
  const element = document.createElement('dl');
  element.className = 'lab-readout';
  const cells = rows.map(([label]) => {
    const dt = document.createElement('dt');
    dt.textContent = label;
    const dd = document.createElement('dd');
    element.append(dt, dd);
    return dd;
  });
  const show = (v: LabValues | null) =>
    rows.forEach(([, format], i) => {
      (cells[i] as HTMLElement).textContent = v ? format(v) : '—';
    });
  show(null);
  return { element, show };
}
