/** Which parameters the article's URL holds: its shared controls' and those its figures follow. */
import { figureRow, type FigureName } from '../figures/registry.ts';
import type { ParamName } from '../state/params.ts';

/** The shared controls beside the article (fig, size and model belong to single embedded figures). */
export const CONTROL_PARAMS: readonly ParamName[] = [
  'le',
  'r',
  'f',
  'cutoff',
  'eye',
  'eyeDist',
  'light',
  'lightDist',
  'theme',
];

/** What the URL of a page showing `figures` holds: the shared settings and whatever those figures follow (their registry rows). */
export function pageParams(figures: Iterable<FigureName>): ParamName[] {
  const names = new Set<ParamName>(CONTROL_PARAMS);
  for (const fig of figures) for (const n of figureRow(fig).follows) names.add(n);
  return [...names];
}
