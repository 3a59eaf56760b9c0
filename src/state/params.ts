/**
 * The one parameter table: name, default, range, step and unit of every setting. The controls, the URL
 * and the views all read it; nothing else holds a default or a range.
 */
import { FIGURE_NAMES } from '../figures/names.ts';

/** A setting's URL key, where it differs from its name in the code. */
interface UrlKey {
  url?: string;
}

/** When a setting does not apply: while setting `param` has the value `value`, for the reason given. */
interface Inactive {
  inactive?: { param: string; value: string; reason: string };
}

/**
 * A number setting: clamped to [min, max], snapped to `step` by the controls (not by the URL). With `log`,
 * its slider runs on a logarithmic scale from `log` (its smallest value above min) to max, and steps
 * through the values 1, 2, 5, 10, 20, … (the number box still takes any value).
 */
export interface NumberParam extends UrlKey, Inactive {
  kind: 'number';
  label: string;
  default: number;
  min: number;
  max: number;
  step: number;
  unit: string;
  integer?: boolean;
  log?: number;
}

/** An on/off setting, written 0 or 1 in the URL. */
export interface BooleanParam extends UrlKey {
  kind: 'boolean';
  label: string;
  default: boolean;
}

/** A setting with a fixed set of values, each shown in words where `words` names it. */
export interface ChoiceParam<T extends string = string> extends UrlKey {
  kind: 'choice';
  label: string;
  default: T;
  choices: readonly T[];
  words?: Readonly<Partial<Record<T, string>>>;
}

export type Param = NumberParam | BooleanParam | ChoiceParam;

/** An eye or light distance (the paper's finite-distance case, in sphere radii), unused while `inactive` holds. */
function distance(label: string, inactive: NonNullable<Inactive['inactive']>): NumberParam {
  return { kind: 'number', label, default: 5, min: 1.5, max: 20, step: 0.1, unit: '', log: 1.5, inactive };
}

/** Every setting, with Figure 5's defaults: [L,E] = 90°, r = 10, f = 4, no N·L cut-off. */
export const PARAMS = {
  le: {
    kind: 'number',
    label: '[L,E]',
    default: 90,
    min: 0,
    max: 180,
    step: 1,
    unit: '°',
  },
  r: {
    kind: 'number',
    label: 'r (R.E exponent)',
    default: 10,
    min: 0,
    max: 1000,
    step: 0.5,
    unit: '',
    log: 0.5,
  },
  f: { kind: 'number', label: 'f (n = f·r)', default: 4, min: 0, max: 16, step: 0.05, unit: '' },
  // The URL keeps the paper's `nl` for the N·L ≤ 0 cut-off.
  cutoff: { kind: 'boolean', label: 'N·L ≤ 0 cut-off', default: false, url: 'nl' },
  eye: {
    kind: 'choice',
    label: 'eye',
    default: 'inf',
    choices: ['inf', 'near'],
    words: { inf: 'at infinity', near: 'at a distance' },
  },
  eyeDist: distance('eye distance', { param: 'eye', value: 'inf', reason: 'the eye is at infinity' }),
  az: { kind: 'number', label: 'light azimuth', default: 0, min: -180, max: 180, step: 1, unit: '°' },
  light: {
    kind: 'choice',
    label: 'light',
    default: 'directional',
    choices: ['directional', 'point'],
    words: { directional: 'directional, at infinity', point: 'a point at a distance' },
  },
  lightDist: distance('light distance', {
    param: 'light',
    value: 'directional',
    reason: 'the light is directional',
  }),
  model: { kind: 'choice', label: 'model', default: 're', choices: ['re', 'nh', 'error'] },
  lobe: {
    kind: 'choice',
    label: 'lab lobes',
    default: 'paper',
    choices: ['paper', 'normalized', 'three', 'beckmann'],
  },
  size: {
    kind: 'number',
    label: 'size',
    default: 256,
    min: 16,
    max: 2048,
    step: 1,
    unit: 'px',
    integer: true,
  },
  // An embed also takes size=auto (its default there): the largest sphere the frame holds (src/embed/fit.ts).
  outline: { kind: 'boolean', label: 'sphere outline', default: false },
  pad: { kind: 'number', label: 'padding', default: 4, min: 0, max: 64, step: 1, unit: 'px', integer: true },
  theme: { kind: 'choice', label: 'theme', default: 'auto', choices: ['auto', 'light', 'dark'] },
  view: { kind: 'choice', label: 'Figure 5 view', default: 'surface', choices: ['surface', 'heatmap'] },
  fig: { kind: 'choice', label: 'figure', default: 'sphere', choices: FIGURE_NAMES },
} as const satisfies Record<string, Param>;

export type ParamName = keyof typeof PARAMS;

type ValueOf<P> = P extends { kind: 'number' }
  ? number
  : P extends { kind: 'boolean' }
    ? boolean
    : P extends { choices: readonly (infer C)[] }
      ? C
      : never;

/** The page's state: one value per parameter. */
export type State = { -readonly [K in ParamName]: ValueOf<(typeof PARAMS)[K]> };

/** The defaults of every parameter, as a fresh state object. */
export function defaultState(): State {
  const s = {} as Record<string, unknown>;
  for (const [name, p] of Object.entries(PARAMS)) s[name] = p.default;
  return s as State;
}

/** The key of parameter `name` in a URL (`nl` for the cut-off; otherwise its name). */
export function urlKey(name: ParamName): string {
  const p: Param = PARAMS[name];
  return p.url ?? name;
}

/** What a choice's value reads as: its words, where the table gives them, or the value itself. */
export function choiceWords(p: ChoiceParam, value: string): string {
  return p.words?.[value] ?? value;
}
