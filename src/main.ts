/**
 * The article's entry: one state for the page, read from the URL and written back to it; the shared
 * controls, the scrubbable and live numbers of the prose, and every figure mounted lazily from its
 * [data-figure] placeholder, the first one in view first and before the rest of the start-up
 * (article/mount-order.ts).
 */
import 'katex/dist/katex.min.css';
import './styles.css';
import { renderEmbedDocs } from './article/embed-docs.ts';
import { renderElementDocs } from './article/embed-element-docs.ts';
import { watchEquations } from './article/equations.ts';
import { bindLiveNumbers } from './article/live.ts';
import { mountInOrder } from './article/mount-order.ts';
import { CONTROL_PARAMS, pageParams } from './article/page-params.ts';
import { bindScrubs } from './article/scrub.ts';
import { figureRow, isFigureName, type FigureName } from './figures/registry.ts';
import { defaultState } from './state/params.ts';
import { createStore } from './state/store.ts';
import { formatParams, parseParams } from './state/url.ts';
import { createControls } from './ui/controls.ts';
import { createPresenter, presentButton, readPresent, withPresent } from './present/present.ts';
import { bindPrint } from './print/print.ts';
import { settingsActions } from './ui/settings-actions.ts';
import { showUrlNotes } from './ui/url-note.ts';

/** The article's figures, by their places' data-figure names. */
const ARTICLE_FIGURES = [...document.querySelectorAll<HTMLElement>('[data-figure]')]
  .map((el) => el.dataset.figure ?? '')
  .filter(isFigureName);
const PAGE_PARAMS = pageParams(ARTICLE_FIGURES);

// The modules run: the note for a page opened from disk (public/file-note.js) does not apply.
document.getElementById('file-note')?.remove();

// `present` (the presentation mode's step) is the page's own key, not a setting.
const presentAt = readPresent(location.search);
const { state, notes } = parseParams(presentAt.rest, defaultState(), PAGE_PARAMS);
const store = createStore(state);
const showTheme = (theme: string) => void (document.documentElement.dataset.theme = theme);
showTheme(state.theme);
store.subscribe((s, changed) => {
  if (changed.has('theme')) showTheme(s.theme);
});

/**
 * The rest of the page's start-up, run once the first figure in view is on screen (or at once for a
 * presentation, whose figure is its own): the shared controls, the URL notes, the equations' scroll
 * boxes, the scrubbable and live numbers of the prose (their places hold an ellipsis until then), the URL
 * kept in step with the state, and the page's tools.
 */
function startUp(): void {
  document.getElementById('controls')?.append(
    createControls(
      CONTROL_PARAMS,
      store,
      'Settings',
      ARTICLE_FIGURES.map((f) => figureRow(f).follows),
    ).element,
    settingsActions(store, PAGE_PARAMS),
  );
  const urlNotes = document.getElementById('url-notes');
  if (urlNotes) showUrlNotes(urlNotes, notes);
  watchEquations(document);
  bindScrubs(document, store);
  const writeUrl = (step: number | null) =>
    history.replaceState(
      null,
      '',
      `${location.pathname}${withPresent(formatParams(store.get(), PAGE_PARAMS), step)}${location.hash}`,
    );
  const presenter = createPresenter(store, writeUrl);
  store.subscribe(() => writeUrl(presenter.step));
  bindLiveNumbers(document, store);
  // The page's own tools, under the settings: Present and Print.
  const tools = document.createElement('div');
  tools.className = 'page-tools';
  tools.append(presentButton(presenter), printButton);
  document.querySelector('.panel')?.append(tools);
  if (presentAt.step !== null) presenter.start(presentAt.step);
}

// A figure's own settings (the lab's lobes and light azimuth, Figure 5's view) get a Reset of their own.
const own = (name: FigureName) => figureRow(name).follows.filter((n) => !CONTROL_PARAMS.includes(n));
// The first figure in view is mounted before anything else; the rest of the start-up and the embedding
// guide once it is on screen.
let started = false;
const startOnce = () => {
  if (!started) startUp();
  started = true;
};
const mounts = mountInOrder(document, store, own, () => {
  startOnce();
  const docs = document.getElementById('embed-docs');
  if (docs) renderEmbedDocs(docs);
  const elementDocs = document.getElementById('embed-element-docs');
  if (elementDocs) renderElementDocs(elementDocs);
});
// Printing is bound at once: a print asked for sooner still waits for every figure to be drawn.
const printButton = bindPrint(() => mounts.all());
if (presentAt.step !== null) startOnce();
