/** The contract between the pages that show figures (the article, the embed page) and each figure's module. */
import type { ParamName, State } from '../state/params.ts';
import type { Store } from '../state/store.ts';

/**
 * A drawn figure: it redraws from the state on `update` (called only when a parameter its registry row
 * follows, or the theme, changed), and frees everything it holds on `dispose`.
 */
export interface FigureView {
  update(state: Readonly<State>, changed: ReadonlySet<ParamName>): void;
  /** Resolves once every update so far is drawn; a figure that draws within its next frame needs none. */
  idle?(): Promise<void>;
  dispose(): void;
}

/** Draws a figure into `root` from the store's state; resolves once it is drawn. */
export type MountFigure = (root: HTMLElement, store: Store) => Promise<FigureView>;
