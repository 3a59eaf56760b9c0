/**
 * The settings' actions: Reset (every setting the page shows, or one figure's own) and Copy link (the
 * URL of exactly the state shown, with a confirmation, or the link to select where copying is refused).
 */
import { defaultState, PARAMS, type ParamName, type State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { formatParams } from '../state/url.ts';

/** A button of `text` that runs `onClick`. */
function button(text: string, onClick: () => void): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.addEventListener('click', onClick);
  return b;
}

/** Sets every one of `names` back to its default. */
export function resetSettings(store: Store, names: readonly ParamName[]): void {
  const d = defaultState();
  const patch: Partial<State> = {};
  for (const n of names) (patch as Record<ParamName, unknown>)[n] = d[n];
  store.set(patch);
}

/** The page's URL for state `s`: its settings among `names` (defaults left out), and the current hash. */
export function linkTo(s: State, names: readonly ParamName[]): string {
  return `${location.origin}${location.pathname}${formatParams(s, names)}${location.hash}`;
}

/** The Reset and Copy link buttons of the page's settings, with their confirmation line. */
export function settingsActions(store: Store, names: readonly ParamName[]): HTMLElement {
  const box = document.createElement('div');
  box.className = 'settings-actions';
  const status = document.createElement('p');
  status.className = 'settings-status';
  status.setAttribute('role', 'status');
  const fallback = document.createElement('input');
  fallback.className = 'settings-link';
  fallback.readOnly = true;
  fallback.hidden = true;
  fallback.setAttribute('aria-label', 'The link to this view, to select and copy');
  const reset = button('Reset all', () => {
    resetSettings(store, names);
    status.textContent = 'Every setting is back at the paper’s Figure 5 values.';
  });
  const copy = button('Copy link', () => {
    const url = linkTo(store.get(), names);
    fallback.value = url;
    const refused = () => {
      fallback.hidden = false;
      fallback.select();
      status.textContent = 'Copying was refused: the link is selected below, copy it from there.';
    };
    if (!navigator.clipboard) return refused();
    navigator.clipboard.writeText(url).then(() => {
      fallback.hidden = true;
      status.textContent = 'Link copied: it opens this page with these settings.';
    }, refused);
  });
  reset.title = `Set ${names.map((n) => PARAMS[n].label).join(', ')} back to their defaults`;
  copy.title = 'Copy the URL of this page with the settings shown';
  box.append(reset, copy, status, fallback);
  return box;
}

/** A figure's own Reset: sets `names` (the settings only that figure follows) back to their defaults. */
export function figureReset(store: Store, names: readonly ParamName[]): HTMLElement {
  const b = button('Reset this figure', () => resetSettings(store, names));
  b.className = 'figure-reset';
  b.setAttribute('aria-label', `Reset this figure’s ${names.map((n) => PARAMS[n].label).join(' and ')}`);
  return b;
}
