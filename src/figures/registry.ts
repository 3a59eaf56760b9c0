/**
 * The figure registry: one row per figure, in the article's order. The state's `fig` choices, the
 * controls, the embed page, the article, the embedding guide, the text alternatives and the tests all
 * read these rows. Loaders are dynamic imports, so this file imports no view. Two parts of each row live
 * apart, for code that must load neither the rest nor a view: its frames (frames.ts, for renh-figure.js)
 * and its place before it is drawn (places.ts, for the build that writes the article's placeholders).
 */
import type { ParamName } from '../state/params.ts';
import { NO_WEBGL } from '../ui/webgl.ts';
import type { MountFigure } from './contract.ts';
import { FRAMES, type FigureFrames } from './frames.ts';
import { FIGURE_NAMES, type FigureName } from './names.ts';
import { PLACES, type FigurePlace } from './places.ts';

export { FIGURE_NAMES, isFigureName, type FigureName } from './names.ts';

/** One figure (keyed by its `fig=` value and `data-figure` attribute): what it shows, what it follows, how big a frame it needs, its code. */
export interface FigureRow extends FigureFrames, FigurePlace {
  /** The URL parameters it follows, besides fig and the frame's (FRAME_PARAMS, which every figure takes). */
  readonly follows: readonly ParamName[];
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
    ...PLACES.vectors,
    follows: ['le'],
    load: () => import('../diagrams/figure1.ts').then((m) => m.mountVectors),
  },
  lab: {
    ...FRAMES.lab,
    ...PLACES.lab,
    follows: ['le', 'az', 'r', 'f', 'cutoff', 'eye', 'eyeDist', 'light', 'lightDist', 'lobe'],
    load: orCpu(() => import('../scene/lab.ts').then((m) => m.mountLab), 'mountLabWithoutWebGL'),
  },
  sphere: {
    ...FRAMES.sphere,
    ...PLACES.sphere,
    follows: ['model', 'le', 'r', 'f', 'cutoff', 'size', 'outline'],
    load: orCpu(() => import('../scene/sphere.ts').then((m) => m.mountSphere), 'mountSphereWithoutWebGL'),
  },
  grid: {
    ...FRAMES.grid,
    ...PLACES.grid,
    follows: ['r'],
    load: orCpu(() => import('../scene/grid.ts').then((m) => m.mountGrid), 'mountGridWithoutWebGL'),
  },
  quadrics: {
    ...FRAMES.quadrics,
    ...PLACES.quadrics,
    follows: ['f'],
    load: orCpu(
      () => import('../scene/quadrics.ts').then((m) => m.mountQuadrics),
      'mountQuadricsWithoutWebGL',
    ),
  },
  normal: {
    ...FRAMES.normal,
    ...PLACES.normal,
    follows: ['le'],
    load: () => import('../scene/figure4.ts').then((m) => m.mountNormal),
  },
  surface: {
    ...FRAMES.surface,
    ...PLACES.surface,
    follows: ['le', 'r', 'f', 'cutoff', 'view'],
    load: () => import('../plots/figure5.ts').then((m) => m.mountFigure5),
  },
  heatmap: {
    ...FRAMES.heatmap,
    ...PLACES.heatmap,
    follows: ['le', 'r', 'f', 'cutoff'],
    load: () => import('../plots/figure5.ts').then((m) => m.mountHeatmap),
  },
  table1: {
    ...FRAMES.table1,
    ...PLACES.table1,
    follows: [],
    load: () => import('../tables/table-view.ts').then((m) => m.mountTable1),
  },
  table2: {
    ...FRAMES.table2,
    ...PLACES.table2,
    follows: ['f'],
    load: () => import('../tables/table-view.ts').then((m) => m.mountTable2),
  },
  table3: {
    ...FRAMES.table3,
    ...PLACES.table3,
    follows: ['f'],
    load: () => import('../tables/table-view.ts').then((m) => m.mountTable3),
  },
  fcurve: {
    ...FRAMES.fcurve,
    ...PLACES.fcurve,
    follows: ['f'],
    load: () => import('../plots/curves.ts').then((m) => m.mountFCurve),
  },
  table2curve: {
    ...FRAMES.table2curve,
    ...PLACES.table2curve,
    follows: ['f'],
    load: () => import('../plots/curves.ts').then((m) => m.mountTable2Curve),
  },
  bestf: {
    ...FRAMES.bestf,
    ...PLACES.bestf,
    follows: ['le', 'r'],
    load: () => import('../plots/best-factor-figure.ts').then((m) => m.mountBestF),
  },
  distance: {
    ...FRAMES.distance,
    ...PLACES.distance,
    follows: ['le', 'r', 'f', 'cutoff', 'eyeDist', 'light', 'lightDist'],
    load: () => import('../plots/distance-figure.ts').then((m) => m.mountDistance),
  },
  reference: {
    ...FRAMES.reference,
    ...PLACES.reference,
    follows: ['le', 'r', 'f'],
    load: () => import('../plots/reference-figure.ts').then((m) => m.mountReference),
  },
  identity: {
    ...FRAMES.identity,
    ...PLACES.identity,
    follows: [],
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
