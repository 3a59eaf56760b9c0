/**
 * The messages an embedded figure posts to the page that frames it (the embedding guide documents each):
 * `renh:error` when the URL asked for something the figure could not give (an unknown figure, a value
 * corrected, a figure that could not be drawn), then `renh:ready` once it is drawn, with the parameters
 * in force and the notes shown. Every message names its figure; none carries markup.
 */
import { FRAME_PARAMS, figureRow, isFigureName, type FigureName } from '../figures/registry.ts';
import type { ParamName, State } from '../state/params.ts';
import { urlKey } from '../state/params.ts';

/** The parameters in force, by URL key: what the figure follows, and theme and pad. */
export type ParamsInForce = Record<string, number | boolean | string>;

/** `renh:ready`: the figure is drawn. */
export interface ReadyMessage {
  type: 'renh:ready';
  fig: FigureName;
  params: ParamsInForce;
  notes: string[];
}

/** `renh:error`: the request was not met as asked; `message` says why (also shown in the frame). */
export interface ErrorMessage {
  type: 'renh:error';
  fig: string;
  message: string;
  notes: string[];
}

const MAX_FIG_SHOWN = 40;

/** The fig= value the URL asked for (shortened), or null when it gave none. */
export function requestedFigure(search: string): string | null {
  const raw = new URLSearchParams(search).get('fig');
  return raw === null ? null : raw.slice(0, MAX_FIG_SHOWN);
}

/** The parameters of `state` that figure `fig` draws with, by URL key (size=auto stays 'auto'). */
export function paramsInForce(fig: FigureName, state: Readonly<State>, autoSize = false): ParamsInForce {
  const names: ParamName[] = [...figureRow(fig).follows, ...FRAME_PARAMS];
  const out: ParamsInForce = {};
  for (const name of names) out[urlKey(name)] = name === 'size' && autoSize ? 'auto' : state[name];
  return out;
}

/** Posts `msg` to the framing page, if there is one (any origin: the message holds nothing private). */
function post(msg: ReadyMessage | ErrorMessage): void {
  if (parent !== window) parent.postMessage(msg, '*');
}

/** Tells the framing page how the figure's request went: `renh:error` if it was not met, then `renh:ready`. */
export function announce(
  state: Readonly<State>,
  notes: readonly string[],
  search: string,
  failure: string | null,
  autoSize = false,
): void {
  // `renh:error` when the URL named an unknown figure, a value had to be corrected or the figure shows an
  // error in its place (`failure`); then `renh:ready` with the parameters in force and the notes.
  const asked = requestedFigure(search);
  const unknown = asked !== null && !isFigureName(asked);
  const problems = [...(failure ? [failure] : []), ...notes];
  if (unknown || problems.length > 0)
    post({
      type: 'renh:error',
      fig: unknown ? asked : state.fig,
      message: unknown ? `Unknown figure "${asked}": showing ${state.fig}` : problems.join('; '),
      notes: [...notes],
    });
  post({
    type: 'renh:ready',
    fig: state.fig,
    params: paramsInForce(state.fig, state, autoSize),
    notes: [...notes],
  });
}
