/**
 * The figures' names, in the article's order: the `fig=` values and the keys of the registry's rows
 * (registry.ts), kept apart from the rows so that the parameter table can list them without importing the
 * loaders (which import every view).
 */

/** Every figure's name (the `fig=` values), in the article's order. */
export const FIGURE_NAMES = [
  'vectors',
  'lab',
  'sphere',
  'grid',
  'quadrics',
  'normal',
  'surface',
  'heatmap',
  'table1',
  'table2',
  'table3',
  'fcurve',
  'table2curve',
  'bestf',
  'distance',
  'reference',
  'identity',
] as const;

/** A figure's name. */
export type FigureName = (typeof FIGURE_NAMES)[number];

/** Whether `name` is a figure's name. */
export function isFigureName(name: string): name is FigureName {
  return (FIGURE_NAMES as readonly string[]).includes(name);
}
