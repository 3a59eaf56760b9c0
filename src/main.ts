/**
 * The article's entry: one state for the page, read from the URL and written back to it; the shared
 * controls, the scrubbable and live numbers of the prose, and every figure mounted lazily from its
 * [data-figure] placeholder.
 */
import 'katex/dist/katex.min.css';
import './styles.css';
import { renderEmbedDocs } from './article/embed-docs.ts';
import { fitEquations } from './article/equations.ts';
import { bindLiveNumbers } from './article/live.ts';
import { bindScrubs } from './article/scrub.ts';
import { figureRow, isFigureName } from './figures/registry.ts';
import { defaultState, type ParamName } from './state/params.ts';
import { createStore } from './state/store.ts';
import { formatParams, parseParams } from './state/url.ts';
import { createControls } from './ui/controls.ts';
import { mountAll } from './ui/mount.ts';
import { settingsActions } from './ui/settings-actions.ts';
import { showUrlNotes } from './ui/url-note.ts';

/** The shared controls beside the article (fig, size and model belong to single embedded figures). */
const CONTROL_PARAMS: ParamName[] = [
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

/** What the page's URL holds: the shared settings and whatever the page's figures follow (their registry rows). */
function pageParams(): ParamName[] {
  const names = new Set<ParamName>(CONTROL_PARAMS);
  for (const el of document.querySelectorAll<HTMLElement>('[data-figure]')) {
    const fig = el.dataset.figure ?? '';
    if (isFigureName(fig)) for (const n of figureRow(fig).follows) names.add(n);
  }
  return [...names];
}
const PAGE_PARAMS = pageParams();

const { state, notes } = parseParams(location.search, defaultState(), PAGE_PARAMS);
const store = createStore(state);
const showTheme = (theme: string) => void (document.documentElement.dataset.theme = theme);
showTheme(state.theme);
store.subscribe((s, changed) => {
  if (changed.has('theme')) showTheme(s.theme);
});
document
  .getElementById('controls')
  ?.append(createControls(CONTROL_PARAMS, store, 'Settings').element, settingsActions(store, PAGE_PARAMS));
const urlNotes = document.getElementById('url-notes');
if (urlNotes) showUrlNotes(urlNotes, notes);
fitEquations(document);
bindScrubs(document, store);
const docs = document.getElementById('embed-docs');
if (docs) renderEmbedDocs(docs);
bindLiveNumbers(document, store);
store.subscribe((s) =>
  history.replaceState(null, '', `${location.pathname}${formatParams(s, PAGE_PARAMS)}${location.hash}`),
);
// A figure's own settings (the lab's lobes and light azimuth, Figure 5's view) get a Reset of their own.
mountAll(document, store, (name) => figureRow(name).follows.filter((n) => !CONTROL_PARAMS.includes(n)));
