/**
 * The embedding guide: for each figure, an iframe snippet and the URL parameters it takes, with their
 * defaults and ranges read from the parameter table (so the guide cannot drift from what the URL accepts).
 */
import { FRAME_PARAMS, figureRows } from '../figures/registry.ts';
import { PARAMS, urlKey, type Param, type ParamName } from '../state/params.ts';

/** A parameter's accepted values, as the URL parser enforces them. */
function accepted(p: Param): string {
  if (p.kind === 'number')
    return `${p.min} to ${p.max}${p.unit}${'integer' in p && p.integer ? ', whole' : ''}`;
  if (p.kind === 'boolean') return '0 or 1';
  return p.choices.join(' | ');
}

/** A parameter's default, written as in a URL. */
function written(p: Param): string {
  return p.kind === 'boolean' ? (p.default ? '1' : '0') : String(p.default);
}

/** Renders the guide into `host`, with snippets pointing at this page's own embed.html. */
export function renderEmbedDocs(host: HTMLElement): void {
  const base = new URL('embed.html', location.href).href;
  const items = figureRows().map(({ name: fig, row: { title, follows, frame } }) => {
    const names: ParamName[] = [...follows, ...FRAME_PARAMS];
    const query = new URLSearchParams({ fig });
    const { width, height } = frame;
    const snippet = `<iframe src="${base}?${query.toString()}" title="${fig} figure" width="${width}" height="${height}" style="border:0" loading="lazy"></iframe>`;
    const section = document.createElement('details');
    const summary = document.createElement('summary');
    const tag = document.createElement('code');
    tag.textContent = `fig=${fig}`;
    summary.append(tag, ` — ${title}`);
    const pre = document.createElement('pre');
    const code = document.createElement('code');
    code.textContent = snippet;
    pre.append(code);
    const table = document.createElement('table');
    table.className = 'params';
    table.createCaption().textContent = `Parameters of fig=${fig}`;
    const head = table.createTHead().insertRow();
    for (const t of ['parameter', 'meaning', 'default', 'accepted']) {
      const th = document.createElement('th');
      th.scope = 'col';
      th.textContent = t;
      head.append(th);
    }
    const body = table.createTBody();
    for (const name of names) {
      const p = PARAMS[name];
      const row = body.insertRow();
      for (const t of [urlKey(name), p.label, written(p), accepted(p)]) row.insertCell().textContent = t;
    }
    section.append(summary, pre, table);
    return section;
  });
  host.replaceChildren(...items);
}
