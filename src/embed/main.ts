/**
 * The single-figure entry for iframes and docs: embed.html?fig=NAME&le=..&r=..&f=..&nl=0|1.
 * The URL is validated once (src/state/url.ts); corrections are shown as a one-line note under the
 * figure. The root gets data-ready="true" and a `ready` event once the figure is drawn (or its message
 * shown).
 */
import { figureRow } from '../figures/registry.ts';
import { parseParams } from '../state/url.ts';
import { createStore } from '../state/store.ts';
import { markReady } from '../ui/message.ts';
import { mountFigure } from '../ui/mount.ts';
import { showUrlNotes } from '../ui/url-note.ts';
import { keyboardScrollable } from '../ui/scrollable.ts';
import { embedSearch, fitFigure } from './fit.ts';
import { announce } from './messages.ts';
import '../styles.css';
import './embed.css';

const root = document.getElementById('figure');
if (root) {
  const { search, autoSize } = embedSearch(location.search);
  const { state, notes } = parseParams(search);
  // The figure's module is asked for before the page is fitted, so that it loads meanwhile; mountFigure
  // asks again, gets the same module and reports a failure.
  figureRow(state.fig)
    .load()
    .catch(() => undefined);
  document.documentElement.dataset.theme = state.theme;
  const body = document.createElement('div');
  body.className = 'figure-body';
  root.append(body);
  showUrlNotes(root, notes);
  // A frame smaller than the figure needs scrolls the figure (embed.css): then the keyboard can scroll it.
  const stopWatching = keyboardScrollable(body);
  const store = createStore(state);
  const fit = fitFigure(root, body, store, autoSize);
  void mountFigure(body, state.fig, store).then((view) => {
    markReady(root);
    const failure = body.querySelector('.figure-message')?.textContent ?? null;
    announce(store.get(), [...notes, ...fit.notes()], location.search, failure, autoSize);
    addEventListener('pagehide', () => {
      fit.stop();
      stopWatching();
      view?.dispose();
    });
  });
}
