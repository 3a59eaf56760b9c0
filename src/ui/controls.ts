/**
 * Controls generated from the parameter table: a labelled slider (logarithmic where the table says so)
 * and number box for each number, a checkbox for each on/off setting, a select for each choice in words;
 * a setting that does not apply is disabled, with the reason in its label. Input writes the store; the store's
 * changes are reflected back into the inputs (so the URL, scrubbed numbers and other controls agree).
 */
import {
  choiceWords,
  PARAMS,
  type NumberParam,
  type Param,
  type ParamName,
  type State,
} from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { decade, fromPosition, niceDown, niceUp, POSITIONS, toPosition, type LogRange } from './log-scale.ts';
import { reportHolds } from './held.ts';

let uid = 0;

/** A control's row and what shows a state in it. */
interface Control {
  row: HTMLElement;
  show: (s: Readonly<State>) => void;
}

/** Why setting `name` does not apply in state `s` to any of `readers`, or null when it does. */
export function inactiveReason(
  name: ParamName,
  s: Readonly<State>,
  readers: readonly (readonly ParamName[])[] = [],
): string | null {
  // Its table's `inactive` rule says when; `readers` are the parameter lists of the figures the controls
  // serve, and one that follows the setting but not its switch reads it whatever the switch says (the
  // distance figure's eye distance).
  const p: Param = PARAMS[name];
  const rule = 'inactive' in p ? p.inactive : undefined;
  if (!rule || String(s[rule.param as ParamName]) !== rule.value) return null;
  const readAnyway = readers.some(
    (follows) => follows.includes(name) && !follows.includes(rule.param as ParamName),
  );
  return readAnyway ? null : rule.reason;
}

/** The keys a log slider handles itself, and the value each moves to from `v`. */
const LOG_KEYS: Record<string, (v: number, r: LogRange) => number> = {
  ArrowUp: niceUp,
  ArrowRight: niceUp,
  ArrowDown: niceDown,
  ArrowLeft: niceDown,
  PageUp: (v, r) => decade(v, true, r),
  PageDown: (v, r) => decade(v, false, r),
  Home: (_, r) => r.min,
  End: (_, r) => r.max,
};

/** The slider of number setting `name`: linear on its step, or logarithmic (log-scale.ts) with `log`. */
function slider(
  name: ParamName,
  p: NumberParam,
  store: Store,
): { range: HTMLInputElement; show: (v: number) => void } {
  const range = document.createElement('input');
  range.type = 'range';
  reportHolds(range);
  const set = (v: number) => store.set({ [name]: Math.min(p.max, Math.max(p.min, v)) });
  if (p.log === undefined) {
    range.min = String(p.min);
    range.max = String(p.max);
    range.step = String(p.step);
    range.addEventListener('input', () => set(Number(range.value)));
    return { range, show: (v) => void (range.value !== String(v) && (range.value = String(v))) };
  }
  const r: LogRange = { min: p.min, max: p.max, low: p.log, step: p.step };
  range.min = '0';
  range.max = String(POSITIONS);
  range.step = '1';
  range.dataset.scale = 'log';
  range.addEventListener('input', () => set(fromPosition(Number(range.value), r)));
  range.addEventListener('keydown', (e) => {
    const move = LOG_KEYS[e.key];
    if (!move) return;
    e.preventDefault();
    set(move(Number(store.get()[name]), r));
  });
  return {
    range,
    show: (v) => {
      const pos = String(toPosition(v, r));
      if (range.value !== pos) range.value = pos;
      range.setAttribute('aria-valuetext', `${v}${p.unit}`);
    },
  };
}

/** A labelled slider and number box for number setting `name`; the box takes any value in range. */
function numberControl(name: ParamName, p: NumberParam, store: Store, row: HTMLElement, id: string) {
  const { range, show: showRange } = slider(name, p, store);
  const box = document.createElement('input');
  box.type = 'number';
  range.id = id;
  box.setAttribute('aria-label', `${p.label} value`);
  box.min = String(p.min);
  box.max = String(p.max);
  box.step = String(p.step);
  box.addEventListener('input', () => {
    const v = Number(box.value);
    if (box.value !== '' && Number.isFinite(v)) store.set({ [name]: Math.min(p.max, Math.max(p.min, v)) });
  });
  // Leaving the box shows the value in use: a clamped number, or the last good one after garbage.
  box.addEventListener('blur', () => void (box.value = String(store.get()[name])));
  const unit = document.createElement('span');
  unit.className = 'unit';
  unit.textContent = p.unit;
  row.append(range, box, unit);
  return {
    inputs: [range, box],
    show: (s: Readonly<State>) => {
      const v = Number(s[name]);
      showRange(v);
      if (box.value !== String(v) && document.activeElement !== box) box.value = String(v);
    },
  };
}

/** One control row for `name`; returns the row and a function that shows a state's value in it. */
function control(name: ParamName, store: Store, readers: readonly (readonly ParamName[])[]): Control {
  const p: Param = PARAMS[name];
  const id = `ctl-${name}-${++uid}`;
  const row = document.createElement('div');
  row.className = `control control-${p.kind}`;
  row.dataset.param = name;
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = p.label;
  row.append(label);
  /** Disables the inputs of a setting that does not apply, and says why in its label. */
  const applies = (inputs: HTMLInputElement[], s: Readonly<State>) => {
    const why = inactiveReason(name, s, readers);
    for (const input of inputs) input.disabled = why !== null;
    row.classList.toggle('control-inactive', why !== null);
    label.textContent = why === null ? p.label : `${p.label} (not used: ${why})`;
  };
  if (p.kind === 'number') {
    const { inputs, show } = numberControl(name, p, store, row, id);
    return { row, show: (s) => (show(s), applies(inputs, s)) };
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
  for (const c of p.choices) select.add(new Option(choiceWords(p, c), c));
  select.addEventListener('change', () => store.set({ [name]: select.value }));
  row.append(select);
  return { row, show: (s) => void (select.value = String(s[name])) };
}

/** A fieldset of controls for `names`, bound to `store`, and its unsubscribe function. */
export function createControls(
  names: readonly ParamName[],
  store: Store,
  legend = 'Settings',
  readers: readonly (readonly ParamName[])[] = [],
): { element: HTMLFieldSetElement; dispose: () => void } {
  // `readers` are the parameter lists of the figures the controls serve (which settings apply:
  // inactiveReason).
  const element = document.createElement('fieldset');
  element.className = 'controls';
  const lg = document.createElement('legend');
  lg.textContent = legend;
  element.append(lg);
  const rows = names.map((n) => control(n, store, readers));
  for (const { row, show } of rows) {
    element.append(row);
    show(store.get());
  }
  const dispose = store.subscribe((s) => rows.forEach(({ show }) => show(s)));
  return { element, dispose };
}
