/**
 * Controls generated from the parameter table: a labelled slider and number box for each number, a
 * checkbox for each on/off setting, a select for each choice. Input writes the store; the store's
 * changes are reflected back into the inputs (so the URL, scrubbed numbers and other controls agree).
 */
import { PARAMS, type ParamName, type State } from '../state/params.ts';
import type { Store } from '../state/store.ts';

let uid = 0;

/** One control row for `name`; returns the row and a function that shows a state's value in it. */
function control(name: ParamName, store: Store): { row: HTMLElement; show: (s: Readonly<State>) => void } {
  const p = PARAMS[name];
  const id = `ctl-${name}-${++uid}`;
  const row = document.createElement('div');
  row.className = `control control-${p.kind}`;
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = p.label;
  row.append(label);
  if (p.kind === 'number') {
    const range = document.createElement('input');
    const box = document.createElement('input');
    range.type = 'range';
    box.type = 'number';
    range.id = id;
    box.setAttribute('aria-label', `${p.label} value`);
    for (const input of [range, box]) {
      input.min = String(p.min);
      input.max = String(p.max);
      input.step = String(p.step);
      input.addEventListener('input', () => {
        const v = Number(input.value);
        if (input.value !== '' && Number.isFinite(v))
          store.set({ [name]: Math.min(p.max, Math.max(p.min, v)) });
      });
    }
    // Leaving the box shows the value in use: a clamped number, or the last good one after garbage.
    box.addEventListener('blur', () => void (box.value = String(store.get()[name])));
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = p.unit;
    row.append(range, box, unit);
    return {
      row,
      show: (s) => {
        const v = String(s[name]);
        if (range.value !== v) range.value = v;
        if (box.value !== v && document.activeElement !== box) box.value = v;
      },
    };
  }
  if (p.kind === 'boolean') {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = id;
    box.addEventListener('change', () => store.set({ [name]: box.checked }));
    row.prepend(box);
    return { row, show: (s) => void (box.checked = s[name] === true) };
  }
  const select = document.createElement('select');
  select.id = id;
  for (const c of p.choices) select.add(new Option(c, c));
  select.addEventListener('change', () => store.set({ [name]: select.value }));
  row.append(select);
  return { row, show: (s) => void (select.value = String(s[name])) };
}

/** A fieldset of controls for `names`, bound to `store`; returns it and an unsubscribe function. */
export function createControls(
  names: readonly ParamName[],
  store: Store,
  legend = 'Settings',
): { element: HTMLFieldSetElement; dispose: () => void } {
  const element = document.createElement('fieldset');
  element.className = 'controls';
  const lg = document.createElement('legend');
  lg.textContent = legend;
  element.append(lg);
  const rows = names.map((n) => control(n, store));
  for (const { row, show } of rows) {
    element.append(row);
    show(store.get());
  }
  const dispose = store.subscribe((s) => rows.forEach(({ show }) => show(s)));
  return { element, dispose };
}
