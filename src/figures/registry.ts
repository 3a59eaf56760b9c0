/**
 * The figure registry: one row per figure, in the article's order. The state's `fig` choices, the
 * controls, the embed page, the article, the embedding guide, the text alternatives and the tests all
 * read these rows. Loaders are dynamic imports, so this file imports no view.
 */
import type { ParamName } from '../state/params.ts';
import { NO_WEBGL } from '../ui/webgl.ts';
import type { MountFigure } from './contract.ts';
import { FRAMES, type FigureFrames } from './frames.ts';
import { FIGURE_NAMES, type FigureName } from './names.ts';

export { FIGURE_NAMES, isFigureName, type FigureName } from './names.ts';

/** One figure (keyed by its `fig=` value and `data-figure` attribute): what it shows, what it follows, how big a frame it needs, its code. */
export interface FigureRow extends FigureFrames {
  /** What the figure shows, in a sentence (its text alternative and its guide entry start with it). */
  readonly title: string;
  /** The URL parameters it follows, besides fig and the frame's (FRAME_PARAMS, which every figure takes). */
  readonly follows: readonly ParamName[];
  /**
   * The room its placeholder holds in the article until it is drawn: about its drawn height (CSS px) in the
   * article's column at 1280 px (`wide`) and at 375 px (`phone`), or its width:height for a figure that
   * scales with its width (`aspect`).
   */
  readonly reserve: { readonly wide: number; readonly phone: number } | { readonly aspect: number };
  /** What its placeholder's status says while it is drawn ("drawing Figure 5: 181 × 181 normals"). */
  readonly busy: string;
  /** Its module's mount, imported on first use. */
  readonly load: () => Promise<MountFigure>;
}

type CpuMount =
  'mountSphereWithoutWebGL' | 'mountLabWithoutWebGL' | 'mountGridWithoutWebGL' | 'mountQuadricsWithoutWebGL';

/**
 * A WebGL 2 figure's loader, falling back to its CPU drawing (scene/cpu-figures.ts) where the browser has
 * no WebGL 2 or refuses this figure its context. No probe context is made first: on software WebGL a
 * context costs tens of ms before the figure's first frame, and the figure's own context answers the same.
 */
const orCpu = (gl: () => Promise<MountFigure>, cpu: CpuMount) => async (): Promise<MountFigure> => {
  const onCpu = () => import('../scene/cpu-figures.ts').then((m) => m[cpu]);
  if (typeof WebGL2RenderingContext === 'undefined') return onCpu();
  const mount = await gl();
  // The mounts throw synchronously when createRenderer does, before touching the page.
  return async (root, store) => {
    try {
      return await mount(root, store);
    } catch (err) {
      if (!(err instanceof Error && err.message === NO_WEBGL)) throw err;
      return (await onCpu())(root, store);
    }
  };
};

/** The parameters every figure takes besides fig: its colours (theme) and its embed frame's padding (pad). */
export const FRAME_PARAMS: readonly ParamName[] = ['theme', 'pad'];

/** One row per figure. */
export const FIGURES: Readonly<Record<FigureName, FigureRow>> = {
  vectors: {
    ...FRAMES.vectors,
    title:
      'Figure 1: the vectors L, N, E, R and H of the coplanar case, with ρ = [R,E], ν = [N,H] and the f of eq. 5 for that ρ',
    follows: ['le'],
    reserve: { wide: 495, phone: 825 },
    busy: 'drawing Figure 1: the vectors of the coplanar case',
    load: () => import('../diagrams/figure1.ts').then((m) => m.mountVectors),
  },
  lab: {
    ...FRAMES.lab,
    title:
      'Sphere lab: unit spheres shaded with the R.E model, the N.H model and their signed difference, or (lab lobes) with energy-normalised lobes, three.js’s MeshPhongMaterial and Cook–Torrance',
    follows: ['le', 'az', 'r', 'f', 'cutoff', 'eye', 'eyeDist', 'light', 'lightDist', 'lobe'],
    reserve: { wide: 540, phone: 630 },
    busy: 'drawing the sphere lab: three shaded spheres',
    load: orCpu(() => import('../scene/lab.ts').then((m) => m.mountLab), 'mountLabWithoutWebGL'),
  },
  sphere: {
    ...FRAMES.sphere,
    title: 'A unit sphere seen from +z, shaded with one specular model at the paper’s pixel scale',
    follows: ['model', 'le', 'r', 'f', 'cutoff', 'size', 'outline'],
    reserve: { wide: 300, phone: 300 },
    busy: 'drawing the sphere',
    load: orCpu(() => import('../scene/sphere.ts').then((m) => m.mountSphere), 'mountSphereWithoutWebGL'),
  },
  grid: {
    ...FRAMES.grid,
    title:
      'Figure 2: spheres for [L,E] = 0°, 45°, 90°, 135° and 160°, rows R.E then N.H with f = 1, 2, 4 and 6',
    follows: ['r'],
    reserve: { aspect: 1 / 0.94 },
    busy: 'drawing Figure 2: 25 spheres, 5 angles × 5 models',
    load: orCpu(() => import('../scene/grid.ts').then((m) => m.mountGrid), 'mountGridWithoutWebGL'),
  },
  quadrics: {
    ...FRAMES.quadrics,
    title: 'Figure 3: a bottle cap, a cylinder and a sphere, R.E with r = 4, 8, 16, 32 beside N.H with 4r',
    follows: ['f'],
    reserve: { aspect: 2.5 },
    busy: 'drawing Figure 3: 24 shapes, 4 exponents × 2 models',
    load: orCpu(
      () => import('../scene/quadrics.ts').then((m) => m.mountQuadrics),
      'mountQuadricsWithoutWebGL',
    ),
  },
  normal: {
    ...FRAMES.normal,
    title:
      'Figure 4: the hemisphere of normals in the paper’s frame, E = [0,0,1] and L in the xz-plane, with a normal’s angles φ from −x and θ from +y',
    follows: ['le'],
    reserve: { wide: 560, phone: 880 },
    busy: 'drawing Figure 4: the hemisphere of normals',
    load: () => import('../scene/figure4.ts').then((m) => m.mountNormal),
  },
  surface: {
    ...FRAMES.surface,
    title: 'Figure 5: the signed pixel error Y = 255((R·E)^r − (N·H)^fr) over the normal angles φ and θ',
    follows: ['le', 'r', 'f', 'cutoff', 'view'],
    reserve: { wide: 680, phone: 790 },
    busy: 'drawing Figure 5: 181 × 181 normals',
    load: () => import('../plots/figure5.ts').then((m) => m.mountFigure5),
  },
  heatmap: {
    ...FRAMES.heatmap,
    title: 'Figure 5 as a heat map: the signed pixel error over the normal angles φ and θ',
    follows: ['le', 'r', 'f', 'cutoff'],
    reserve: { wide: 680, phone: 790 },
    busy: 'drawing Figure 5 as a heat map: 181 × 181 normals',
    load: () => import('../plots/figure5.ts').then((m) => m.mountHeatmap),
  },
  table1: {
    ...FRAMES.table1,
    title: 'Table 1: the required factor f against ρ for coplanar L, N, E (eq. 5)',
    follows: [],
    reserve: { wide: 800, phone: 820 },
    busy: 'computing Table 1: the factor f at the paper’s 10 angles',
    load: () => import('../tables/table-view.ts').then((m) => m.mountTable1),
  },
  table2: {
    ...FRAMES.table2,
    title: 'Table 2: the coplanar pixel error of f = 4 against ρ and r (eq. 6)',
    follows: ['f'],
    reserve: { wide: 700, phone: 745 },
    busy: 'computing Table 2: the coplanar error for each ρ and r',
    load: () => import('../tables/table-view.ts').then((m) => m.mountTable2),
  },
  table3: {
    ...FRAMES.table3,
    title: 'Table 3: the largest pixel error over all normals against r and [L,E]',
    follows: ['f'],
    reserve: { wide: 930, phone: 980 },
    busy: 'computing Table 3: 63 maxima over all normals',
    load: () => import('../tables/table-view.ts').then((m) => m.mountTable3),
  },
  fcurve: {
    ...FRAMES.fcurve,
    title: 'Table 1 as a curve: the required factor f against ρ (eq. 5), with the paper’s printed values',
    follows: ['f'],
    reserve: { wide: 410, phone: 445 },
    busy: 'drawing Table 1 as a curve: f for ρ from 0° to 90°',
    load: () => import('../plots/curves.ts').then((m) => m.mountFCurve),
  },
  table2curve: {
    ...FRAMES.table2curve,
    title: 'Table 2 as curves: the coplanar pixel error against ρ for each r, with the paper’s values',
    follows: ['f'],
    reserve: { wide: 400, phone: 445 },
    busy: 'drawing Table 2 as curves: the coplanar error for each r',
    load: () => import('../plots/curves.ts').then((m) => m.mountTable2Curve),
  },
  bestf: {
    ...FRAMES.bestf,
    title:
      'The best factor f* against [L,E] for several r, beside f = 4 and the large-r limit 4cos([L,E]/2), and the errors they leave',
    follows: ['le', 'r'],
    reserve: { wide: 760, phone: 910 },
    busy: 'computing the best factor f* for each [L,E]',
    load: () => import('../plots/best-factor-figure.ts').then((m) => m.mountBestF),
  },
  distance: {
    ...FRAMES.distance,
    title:
      'The largest pixel error against the distance of the eye or of a point light, and the error surface with the eye at a finite distance',
    follows: ['le', 'r', 'f', 'cutoff', 'eyeDist', 'light', 'lightDist'],
    reserve: { wide: 1060, phone: 1090 },
    busy: 'computing the largest error at each eye and light distance',
    load: () => import('../plots/distance-figure.ts').then((m) => m.mountDistance),
  },
  reference: {
    ...FRAMES.reference,
    title:
      'The R.E, N.H and Beckmann lobes along the meridian and the coplanar plane through H, and which of R.E and N.H is closer',
    follows: ['le', 'r', 'f'],
    reserve: { wide: 800, phone: 1000 },
    busy: 'computing the R.E, N.H and Beckmann lobes',
    load: () => import('../plots/reference-figure.ts').then((m) => m.mountReference),
  },
  identity: {
    ...FRAMES.identity,
    title:
      'The identity explorer: three unit vectors L, E, N on a sphere and the terms of eqs. 10 and 11, which sum to zero',
    follows: [],
    reserve: { wide: 670, phone: 1130 },
    busy: 'drawing the identity explorer',
    load: () => import('../explorer/identity.ts').then((m) => m.mountIdentity),
  },
};

/** The registry row of figure `name`. */
export function figureRow(name: FigureName): FigureRow {
  return FIGURES[name];
}

/** Every row with its name, in the article's order. */
export function figureRows(): { name: FigureName; row: FigureRow }[] {
  return FIGURE_NAMES.map((name) => ({ name, row: FIGURES[name] }));
}
