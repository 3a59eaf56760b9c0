/**
 * The presentation's script: the paper's key states in the order a lecture meets them, each a figure, the
 * settings it shows and a one-line caption whose numbers the math module computes from those settings.
 */
import type { FigureName } from '../figures/names.ts';
import { maxPixelError, requiredF } from '../math/index.ts';
import type { State } from '../state/params.ts';
import { fmt } from '../ui/format.ts';

/** One step: the figure shown, the settings it sets, and its caption at a state. */
export interface Step {
  figure: FigureName;
  patch: Partial<State>;
  caption: (s: Readonly<State>) => string;
}

/** The settings every step starts from (the paper's: no cut-off, eye and light at infinity). */
const BASE: Partial<State> = {
  le: 90,
  r: 10,
  f: 4,
  cutoff: false,
  eye: 'inf',
  light: 'directional',
  az: 0,
  lobe: 'paper',
  view: 'surface',
};

/** The largest error of the state (Table 3's entry), as "X levels at φ = …, θ = …". */
function peak(s: Readonly<State>): string {
  const m = maxPixelError(s.le, s.r, s.f);
  return `${fmt(m.value, 2)} levels, at φ = ${fmt(m.phiDeg, 1)}°, θ = ${fmt(m.thetaDeg, 1)}°`;
}

const step = (figure: FigureName, patch: Partial<State>, caption: Step['caption']): Step => ({
  figure,
  patch: { ...BASE, ...patch },
  caption,
});

/** The five [L,E] of Figure 2, r = 10 / 40 / 200, f = 1 / 2 / 4 / 6, coplanar and off-plane, the maximum at 90°. */
export const SCRIPT: readonly Step[] = [
  step(
    'grid',
    { r: 10 },
    (s) => `Figure 2: R.E above N.H with f = 1, 2, 4, 6, for five [L,E], at r = ${fmt(s.r, 0)}`,
  ),
  ...[0, 45, 90, 135, 160].map((le) =>
    step(
      'lab',
      { le },
      (s) =>
        `[L,E] = ${fmt(s.le, 0)}°, r = ${fmt(s.r, 0)}, f = ${fmt(s.f, 0)}: the largest error is ${peak(s)}`,
    ),
  ),
  ...[10, 40, 200].map((r) =>
    step(
      'surface',
      { le: 135, r },
      (s) => `r = ${fmt(s.r, 0)} at [L,E] = ${fmt(s.le, 0)}°: the largest error is ${peak(s)}`,
    ),
  ),
  ...[1, 2, 4, 6].map((f) =>
    step(
      'lab',
      { f },
      (s) =>
        `f = ${fmt(s.f, 0)} (n = ${fmt(s.f * s.r, 0)}) at [L,E] = ${fmt(s.le, 0)}°: the largest error is ${peak(s)}`,
    ),
  ),
  step(
    'fcurve',
    {},
    () =>
      `Coplanar L, N, E: N.H matches R.E with f = ${fmt(requiredF(30), 2)} at ρ = 30°, ${fmt(requiredF(80), 2)} at ρ = 80°`,
  ),
  step('table2curve', {}, (s) => {
    const m = maxPixelError(0, s.r, s.f);
    return `Coplanar, f = ${fmt(s.f, 0)}: the largest error at r = ${fmt(s.r, 0)} is ${fmt(Math.abs(m.value), 3)} levels`;
  }),
  step(
    'normal',
    { le: 120 },
    (s) => `Off the plane, [L,E] = ${fmt(s.le, 0)}°: the largest error is ${peak(s)}`,
  ),
  step(
    'surface',
    { le: 90 },
    (s) =>
      `The maximum at [L,E] = 90°, f = 4: ${fmt(maxPixelError(90, s.r, 4).value, 2)} levels, whatever r (here ${fmt(s.r, 0)})`,
  ),
];
