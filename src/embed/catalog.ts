/** What each figure shows and which URL parameters it reads: for its text alternative and the embedding guide. */
import type { FigureName, ParamName } from '../state/params.ts';

/** Per figure: the URL parameters it follows (besides fig and theme, which every figure takes). */
export const FIGURE_PARAMS: Record<FigureName, readonly ParamName[]> = {
  vectors: ['le'],
  normal: ['le'],
  lab: ['le', 'az', 'r', 'f', 'nl', 'eye', 'eyeDist', 'light', 'lightDist', 'lobe'],
  sphere: ['model', 'le', 'r', 'f', 'nl', 'size'],
  grid: ['r'],
  quadrics: ['f'],
  surface: ['le', 'r', 'f', 'nl'],
  heatmap: ['le', 'r', 'f', 'nl'],
  table1: [],
  table2: ['f'],
  table3: ['f'],
  fcurve: ['f'],
  table2curve: ['f'],
  bestf: ['le', 'r'],
  distance: ['le', 'r', 'f', 'nl', 'eyeDist', 'light', 'lightDist'],
  reference: ['le', 'r', 'f'],
  identity: [],
};

/** What each figure shows, in a sentence. */
export const FIGURE_TITLES: Record<FigureName, string> = {
  vectors:
    'Figure 1: the vectors L, N, E, R and H of the coplanar case, with ρ = [R,E], ν = [N,H] and the f of eq. 5 for that ρ',
  normal:
    'Figure 4: the hemisphere of normals in the paper’s frame, E = [0,0,1] and L in the xz-plane, with a normal’s angles φ from −x and θ from +y',
  lab: 'Sphere lab: unit spheres shaded with the R.E model, the N.H model and their signed difference, or (lab lobes) with energy-normalised lobes, three.js’s MeshPhongMaterial and Cook–Torrance',
  sphere: 'A unit sphere seen from +z, shaded with one specular model at the paper’s pixel scale',
  grid: 'Figure 2: spheres for [L,E] = 0°, 45°, 90°, 135° and 160°, rows R.E then N.H with f = 1, 2, 4 and 6',
  quadrics: 'Figure 3: a bottle cap, a cylinder and a sphere, R.E with r = 4, 8, 16, 32 beside N.H with 4r',
  surface: 'Figure 5: the signed pixel error Y = 255((R·E)^r − (N·H)^fr) over the normal angles φ and θ',
  heatmap: 'Figure 5 as a heat map: the signed pixel error over the normal angles φ and θ',
  table1: 'Table 1: the required factor f against ρ for coplanar L, N, E (eq. 5)',
  table2: 'Table 2: the coplanar pixel error of f = 4 against ρ and r (eq. 6)',
  table3: 'Table 3: the largest pixel error over all normals against r and [L,E]',
  fcurve: 'Table 1 as a curve: the required factor f against ρ (eq. 5), with the paper’s printed values',
  table2curve: 'Table 2 as curves: the coplanar pixel error against ρ for each r, with the paper’s values',
  bestf:
    'The best factor f* against [L,E] for several r, beside f = 4 and the large-r limit 4cos([L,E]/2), and the errors they leave',
  distance:
    'The largest pixel error against the distance of the eye or of a point light, and the error surface with the eye at a finite distance',
  reference:
    'The R.E, N.H and Beckmann lobes along the meridian and the coplanar plane through H, and which of R.E and N.H is closer',
  identity:
    'The identity explorer: three unit vectors L, E, N on a sphere and the terms of eqs. 10 and 11, which sum to zero',
};

/**
 * Per figure: a frame it fills without scrolling (CSS px), for the embedding guide's snippets. A smaller
 * frame still shows everything: the figure scrolls inside it (embed.css). A browser test holds each
 * figure to its size.
 */
export const FIGURE_FRAMES: Record<FigureName, { width: number; height: number }> = {
  vectors: { width: 640, height: 520 },
  normal: { width: 640, height: 560 },
  lab: { width: 640, height: 600 },
  sphere: { width: 300, height: 300 },
  grid: { width: 640, height: 540 },
  quadrics: { width: 640, height: 260 },
  surface: { width: 640, height: 480 },
  heatmap: { width: 640, height: 480 },
  table1: { width: 640, height: 840 },
  table2: { width: 640, height: 760 },
  table3: { width: 640, height: 960 },
  fcurve: { width: 640, height: 400 },
  table2curve: { width: 640, height: 400 },
  bestf: { width: 640, height: 640 },
  distance: { width: 640, height: 800 },
  reference: { width: 640, height: 680 },
  identity: { width: 640, height: 420 },
};
