/** Tables 1–3 as live HTML tables computed by the math module, beside the paper's printed values. */
import type { FigureView, MountFigure } from '../figures/contract.ts';
import type { Store } from '../state/store.ts';
import { createControls } from '../ui/controls.ts';
import { fmt } from '../ui/format.ts';
import { setHover } from '../ui/hover.ts';
import { keyboardScrollable } from '../ui/scrollable.ts';
import { copyText, downloadText } from './export.ts';
import {
  table1Comparison,
  table2Comparison,
  table3Comparison,
  toCsv,
  type Cell,
  type Comparison,
} from './compare.ts';
import './tables.css';

/** A span with a class and text. */
function span(className: string, text: string): HTMLSpanElement {
  const s = document.createElement('span');
  s.className = className;
  s.textContent = text;
  return s;
}

/** One cell's content: ours, (φ, θ) for Table 3, the paper's value and the difference. */
function fillCell(td: HTMLTableCellElement, c: Cell, t: Comparison): void {
  td.replaceChildren(span('ours', fmt(c.ours, t.digits)));
  td.dataset.ours = String(c.ours);
  if (c.at) {
    td.append(span('at', `φ ${fmt(c.at.phiDeg, 1)}°, θ ${fmt(c.at.thetaDeg, 1)}°`));
    td.dataset.phi = String(c.at.phiDeg);
    td.dataset.theta = String(c.at.thetaDeg);
  }
  if (c.paper !== null && c.diff !== null) {
    const paper = t.paperDigits === null ? String(c.paper).replace('-', '−') : fmt(c.paper, t.paperDigits);
    td.append(span('paper', `paper ${paper}`), span('diff', `Δ ${fmt(c.diff, t.digits)}`));
    td.dataset.paper = String(c.paper);
    td.dataset.diff = String(c.diff);
  }
  const differs = c.agrees === false && t.f === t.paperF;
  td.classList.toggle('differs', differs);
  td.title = differs ? 'differs from the paper by more than its printed rounding' : '';
}

/** The <table> for a comparison. */
function renderTable(t: Comparison): HTMLTableElement {
  const table = document.createElement('table');
  table.className = `compare-table compare-${t.id}`;
  table.createCaption().textContent = t.caption;
  const head = table.createTHead().insertRow();
  for (const text of [t.corner, ...t.columns.map((c) => c.label)]) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = text;
    head.append(th);
  }
  const body = table.createTBody();
  for (const row of t.rows) {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = row.label;
    tr.append(th);
    row.cells.forEach((c, j) => {
      const td = tr.insertCell();
      fillCell(td, c, t);
      if (c.at) td.dataset.le = String(t.columns[j]?.value);
    });
  }
  return table;
}

/** The note under a table: how to read a cell, and which f the paper's values are for. */
function noteText(t: Comparison): string {
  const base =
    'Each cell: our value (math module), the paper’s printed value and the difference Δ = ours − paper; ' +
    'cells marked ◆ differ by more than the paper’s rounding.';
  if (t.f === undefined || t.f === t.paperF) return base;
  return `${base} The paper printed f = ${t.paperF} only: at f = ${t.f} its values and Δ are for comparison.`;
}

/** A button with a label. */
function button(text: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  return b;
}

/** A table figure's elements: the toolbar (copy, download, status), holder, note and CSV fallback. */
function tableLayout(root: HTMLElement, store: Store, withControl: boolean) {
  const figure = document.createElement('figure');
  figure.className = 'table-figure';
  const toolbar = document.createElement('div');
  toolbar.className = 'table-toolbar';
  const copy = button('Copy CSV');
  const download = button('Download CSV');
  const status = document.createElement('span');
  status.className = 'table-status';
  status.setAttribute('role', 'status');
  toolbar.append(copy, download, status);
  const holder = document.createElement('div');
  holder.className = 'table-holder';
  holder.setAttribute('role', 'region');
  holder.setAttribute('aria-label', 'The table (scrolls sideways when wider than the screen)');
  const note = document.createElement('p');
  note.className = 'table-note';
  const fallback = document.createElement('textarea');
  fallback.className = 'table-fallback';
  fallback.readOnly = true;
  fallback.hidden = true;
  fallback.setAttribute('aria-label', 'The table as CSV, to select and copy');
  const controls = withControl ? createControls(['f'], store, 'Table 3 settings') : null;
  figure.append(...(controls ? [controls.element] : []), toolbar, holder, note, fallback);
  root.append(figure);
  return { figure, copy, download, status, holder, note, fallback, controls };
}

/** Table 3's locations: hovering a cell publishes its normal (with its column's [L,E]) to Figure 4. */
function bindCellHover(holder: HTMLElement): void {
  holder.addEventListener('pointerover', (e) => {
    const td = (e.target as Element).closest<HTMLElement>('td[data-phi]');
    if (td)
      setHover({
        phiDeg: Number(td.dataset.phi),
        thetaDeg: Number(td.dataset.theta),
        source: 'table',
        leDeg: Number(td.dataset.le),
      });
  });
  holder.addEventListener('pointerleave', () => setHover(null));
}

/** Binds the toolbar's Copy CSV (with the text to select when copying is refused) and Download CSV. */
function bindExport(parts: ReturnType<typeof tableLayout>, current: () => Comparison): void {
  const { copy, download, status, fallback } = parts;
  copy.addEventListener('click', () => {
    const t = current();
    const csv = toCsv(t);
    void copyText(csv).then((ok) => {
      status.textContent = ok ? `Copied ${t.id} as CSV.` : 'Copying was refused: select the text below.';
      fallback.hidden = ok;
      if (!ok) {
        fallback.value = csv;
        fallback.select();
      }
    });
  });
  download.addEventListener('click', () => {
    const t = current();
    downloadText(toCsv(t), `${t.id}${t.f === undefined ? '' : `-f${t.f}`}.csv`);
    status.textContent = `Downloaded ${t.id} as CSV.`;
  });
}

/** Mounts one live table into `root`; `compute` builds it from the state. */
function mountTable(
  root: HTMLElement,
  store: Store,
  compute: (f: number) => Comparison,
  withControl: boolean,
): FigureView {
  const parts = tableLayout(root, store, withControl);
  const { figure, holder, note, controls } = parts;
  // It scrolls sideways on a narrow screen: a labelled region the keyboard can then reach and scroll.
  const stopWatching = keyboardScrollable(holder);
  bindCellHover(holder);
  let current = compute(store.get().f);
  const render = () => {
    holder.replaceChildren(renderTable(current));
    note.textContent = noteText(current);
  };
  render();
  bindExport(parts, () => current);
  return {
    update(s, changed) {
      if (!changed.has('f') || current.f === undefined) return;
      current = compute(s.f);
      render();
    },
    dispose() {
      controls?.dispose();
      stopWatching();
      figure.remove();
    },
  };
}

/** fig=table1: Table 1 (eq. 5), beside the paper's values. */
export const mountTable1: MountFigure = (root, store) =>
  Promise.resolve(mountTable(root, store, () => table1Comparison(), false));

/** fig=table2: Table 2 (eq. 6) for the state's f, beside the paper's f = 4 values. */
export const mountTable2: MountFigure = (root, store) =>
  Promise.resolve(mountTable(root, store, (f) => table2Comparison(f), false));

/** fig=table3: Table 3 for any f (its own f control), with where each extreme lies. */
export const mountTable3: MountFigure = (root, store) =>
  Promise.resolve(mountTable(root, store, (f) => table3Comparison(f), true));
