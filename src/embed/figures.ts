/** Which module draws each figure, loaded only when that figure is asked for. */
import type { FigureName } from '../state/params.ts';
import { hasWebGL2, NO_WEBGL } from '../ui/webgl.ts';
import type { MountFigure } from './figure.ts';

/**
 * The WebGL 2 figure, or its CPU drawing (scene/cpu-figures.ts) where the browser has no WebGL 2, or
 * refuses this figure its context (the probe can succeed while a later context fails).
 */
const orCpu =
  (
    gl: () => Promise<MountFigure>,
    cpu: 'mountSphereCpu' | 'mountLabCpu' | 'mountGridCpu' | 'mountQuadricsCpu',
  ) =>
  async (): Promise<MountFigure> => {
    const onCpu = () => import('../scene/cpu-figures.ts').then((m) => m[cpu]);
    if (!hasWebGL2()) return onCpu();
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

/** Each figure's loader: its module's mount, imported on first use. */
export const FIGURE_LOADERS: Record<FigureName, () => Promise<MountFigure>> = {
  vectors: () => import('../diagrams/figure1.ts').then((m) => m.mountVectors),
  normal: () => import('../scene/figure4.ts').then((m) => m.mountNormal),
  lab: orCpu(() => import('../scene/lab.ts').then((m) => m.mount), 'mountLabCpu'),
  sphere: orCpu(() => import('../scene/sphere.ts').then((m) => m.mount), 'mountSphereCpu'),
  grid: orCpu(() => import('../scene/grid.ts').then((m) => m.mount), 'mountGridCpu'),
  quadrics: orCpu(() => import('../scene/quadrics.ts').then((m) => m.mount), 'mountQuadricsCpu'),
  surface: () => import('../plots/figure5.ts').then((m) => m.mountSurface),
  heatmap: () => import('../plots/figure5.ts').then((m) => m.mountHeatmap),
  table1: () => import('../tables/table-view.ts').then((m) => m.mountTable1),
  table2: () => import('../tables/table-view.ts').then((m) => m.mountTable2),
  table3: () => import('../tables/table-view.ts').then((m) => m.mountTable3),
  fcurve: () => import('../plots/curves.ts').then((m) => m.mountFCurve),
  table2curve: () => import('../plots/curves.ts').then((m) => m.mountTable2Curve),
  bestf: () => import('../plots/best-factor-figure.ts').then((m) => m.mountBestF),
  distance: () => import('../plots/distance-figure.ts').then((m) => m.mountDistance),
  reference: () => import('../plots/reference-figure.ts').then((m) => m.mountReference),
  identity: () => import('../explorer/identity.ts').then((m) => m.mountIdentity),
};
