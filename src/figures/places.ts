/**
 * Each figure's place in the article before it is drawn (its title, what its status says, the room it
 * holds), the part of its registry row (registry.ts) that the build writes into the article's HTML
 * (vite-plugins/article-html.ts), so that the first paint shows every placeholder: kept apart so that the
 * build loads no loader or view.
 */
import type { FigureName } from './names.ts';

/** What a figure's place shows and holds until it is drawn. */
export interface FigurePlace {
  /** What the figure shows, in a sentence (its text alternative and its guide entry start with it). */
  readonly title: string;
  /**
   * The room its placeholder holds in the article until it is drawn: about its drawn height (CSS px) in the
   * article's column at 1280 px (`wide`) and at 375 px (`phone`), or its width:height for a figure that
   * scales with its width (`aspect`).
   */
  readonly reserve: { readonly wide: number; readonly phone: number } | { readonly aspect: number };
  /** What its placeholder's status says while it is drawn ("drawing Figure 5: 181 × 181 normals"). */
  readonly busy: string;
}

/** The places of every figure. */
export const PLACES: Readonly<Record<FigureName, FigurePlace>> = {
  vectors: {
    title:
      'Figure 1: the vectors L, N, E, R and H of the coplanar case, with ρ = [R,E], ν = [N,H] and the f of eq. 5 for that ρ',
    reserve: { wide: 495, phone: 825 },
    busy: 'drawing Figure 1: the vectors of the coplanar case',
  },
  lab: {
    title:
      'Sphere lab: unit spheres shaded with the R.E model, the N.H model and their signed difference, or (lab lobes) with energy-normalised lobes, three.js’s MeshPhongMaterial and Cook–Torrance',
    reserve: { wide: 540, phone: 630 },
    busy: 'drawing the sphere lab: three shaded spheres',
  },
  sphere: {
    title: 'A unit sphere seen from +z, shaded with one specular model at the paper’s pixel scale',
    reserve: { wide: 300, phone: 300 },
    busy: 'drawing the sphere',
  },
  grid: {
    title:
      'Figure 2: spheres for [L,E] = 0°, 45°, 90°, 135° and 160°, rows R.E then N.H with f = 1, 2, 4 and 6',
    reserve: { aspect: 1 / 0.94 },
    busy: 'drawing Figure 2: 25 spheres, 5 angles × 5 models',
  },
  quadrics: {
    title: 'Figure 3: a bottle cap, a cylinder and a sphere, R.E with r = 4, 8, 16, 32 beside N.H with 4r',
    reserve: { aspect: 2.5 },
    busy: 'drawing Figure 3: 24 shapes, 4 exponents × 2 models',
  },
  normal: {
    title:
      'Figure 4: the hemisphere of normals in the paper’s frame, E = [0,0,1] and L in the xz-plane, with a normal’s angles φ from −x and θ from +y',
    reserve: { wide: 560, phone: 880 },
    busy: 'drawing Figure 4: the hemisphere of normals',
  },
  surface: {
    title: 'Figure 5: the signed pixel error Y = 255((R·E)^r − (N·H)^fr) over the normal angles φ and θ',
    reserve: { wide: 680, phone: 790 },
    busy: 'drawing Figure 5: 181 × 181 normals',
  },
  heatmap: {
    title: 'Figure 5 as a heat map: the signed pixel error over the normal angles φ and θ',
    reserve: { wide: 680, phone: 790 },
    busy: 'drawing Figure 5 as a heat map: 181 × 181 normals',
  },
  table1: {
    title: 'Table 1: the required factor f against ρ for coplanar L, N, E (eq. 5)',
    reserve: { wide: 800, phone: 820 },
    busy: 'computing Table 1: the factor f at the paper’s 10 angles',
  },
  table2: {
    title: 'Table 2: the coplanar pixel error of f = 4 against ρ and r (eq. 6)',
    reserve: { wide: 700, phone: 745 },
    busy: 'computing Table 2: the coplanar error for each ρ and r',
  },
  table3: {
    title: 'Table 3: the largest pixel error over all normals against r and [L,E]',
    reserve: { wide: 930, phone: 980 },
    busy: 'computing Table 3: 63 maxima over all normals',
  },
  fcurve: {
    title: 'Table 1 as a curve: the required factor f against ρ (eq. 5), with the paper’s printed values',
    reserve: { wide: 410, phone: 445 },
    busy: 'drawing Table 1 as a curve: f for ρ from 0° to 90°',
  },
  table2curve: {
    title: 'Table 2 as curves: the coplanar pixel error against ρ for each r, with the paper’s values',
    reserve: { wide: 400, phone: 445 },
    busy: 'drawing Table 2 as curves: the coplanar error for each r',
  },
  bestf: {
    title:
      'The best factor f* against [L,E] for several r, beside f = 4 and the large-r limit 4cos([L,E]/2), and the errors they leave',
    reserve: { wide: 760, phone: 910 },
    busy: 'computing the best factor f* for each [L,E]',
  },
  distance: {
    title:
      'The largest pixel error against the distance of the eye or of a point light, and the error surface with the eye at a finite distance',
    reserve: { wide: 1060, phone: 1090 },
    busy: 'computing the largest error at each eye and light distance',
  },
  reference: {
    title:
      'The R.E, N.H and Beckmann lobes along the meridian and the coplanar plane through H, and which of R.E and N.H is closer',
    reserve: { wide: 800, phone: 1000 },
    busy: 'computing the R.E, N.H and Beckmann lobes',
  },
  identity: {
    title:
      'The identity explorer: three unit vectors L, E, N on a sphere and the terms of eqs. 10 and 11, which sum to zero',
    reserve: { wide: 670, phone: 1130 },
    busy: 'drawing the identity explorer',
  },
};

/** A placeholder as data: the attributes and CSS properties of the figure's element, and its two lines. */
export interface PlaceholderMarkup {
  readonly attributes: Readonly<Record<string, string>>;
  /** CSS custom properties (styles.css reads them for the reserved room). */
  readonly style: Readonly<Record<string, string>>;
  readonly title: string;
  /** The role="status" line. */
  readonly status: string;
}

/** Figure `name`'s placeholder, which the build writes into the article's HTML (ui/placeholder.ts removes it). */
export function placeholderMarkup(name: FigureName): PlaceholderMarkup {
  const { title, reserve, busy } = PLACES[name];
  return {
    attributes: { role: 'figure', 'aria-label': title, 'aria-busy': 'true' },
    style:
      'aspect' in reserve
        ? { '--reserve-aspect': String(reserve.aspect) }
        : { '--reserve': `${reserve.wide}px`, '--reserve-phone': `${reserve.phone}px` },
    title,
    status: `${busy}…`,
  };
}
