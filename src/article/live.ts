/**
 * Binds the numbers in the prose (live-numbers.ts) to the page: each <output data-live=NAME> shows
 * LIVE[NAME](state), recomputed only when a parameter it reads has changed; the slow ones in a worker.
 */
import { Cancelled, createCompute } from '../plots/beyond-compute.ts';
import type { ParamName, State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { errorMessage } from '../ui/format.ts';
import { LIVE, type Live } from './live-numbers.ts';

export { LIVE, type Live } from './live-numbers.ts';

/** Slow numbers wait until the state has been still this long (at load too) and the page is idle (at the
 * latest IDLE_TIMEOUT_MS later), then go to the worker, so neither the figures nor a dragged slider waits
 * for them. */
const SLOW_DELAY_MS = 200;
const IDLE_TIMEOUT_MS = 2000;

/** requestIdleCallback, or the next task where a browser has none (Safari). */
const whenIdle = (fn: () => void): (() => void) => {
  if (typeof requestIdleCallback === 'function') {
    const id = requestIdleCallback(fn, { timeout: IDLE_TIMEOUT_MS });
    return () => cancelIdleCallback(id);
  }
  const id = setTimeout(fn, 0);
  return () => clearTimeout(id);
};

/** Fills every <output data-live> under `root` and keeps it in step with the store; returns the unbinding. */
export function bindLiveNumbers(root: ParentNode, store: Store): () => void {
  const outputs = [...root.querySelectorAll<HTMLOutputElement>('output[data-live]')].flatMap((el) => {
    const live = LIVE[el.dataset.live ?? ''];
    if (!live) {
      el.textContent = '?';
      el.title = `unknown live number "${el.dataset.live ?? ''}"`;
      return [];
    }
    return [{ el, live, name: el.dataset.live ?? '' }];
  });
  type Output = (typeof outputs)[number];
  const failed = (el: HTMLOutputElement, err: unknown) => {
    el.textContent = '—';
    el.title = errorMessage(err);
  };
  const fill = (el: HTMLOutputElement, live: Live, s: Readonly<State>) => {
    el.classList.remove('stale');
    el.removeAttribute('aria-busy');
    try {
      el.textContent = live.text(s);
    } catch (err) {
      failed(el, err);
    }
  };
  const compute = createCompute();
  let timer: ReturnType<typeof setTimeout> | undefined,
    cancelIdle = () => {};
  const pending = new Set<Output>(),
    inFlight = new Set<Output>();
  const runSlow = () => {
    const state = { ...store.get() };
    for (const o of pending) {
      inFlight.add(o);
      compute.run('liveText', { name: o.name, state }).then(
        (text) => {
          inFlight.delete(o);
          o.el.textContent = text;
        },
        (err: unknown) => {
          if (err instanceof Cancelled) return;
          inFlight.delete(o);
          failed(o.el, err);
        },
      );
    }
    pending.clear();
  };
  const show = (s: Readonly<State>, changed?: ReadonlySet<ParamName>) => {
    const due = outputs.filter(({ live }) => !changed || live.reads.some((n) => changed.has(n)));
    for (const o of due) {
      if (!o.live.slow) fill(o.el, o.live, s);
      else {
        pending.add(o);
        // A number still showing older settings says so (dimmed) until it is recomputed.
        if (o.el.textContent !== '') o.el.classList.add('stale');
        o.el.setAttribute('aria-busy', 'true');
      }
    }
    if (pending.size === 0) return;
    // The worker's jobs in flight were asked for an older state: stop them and ask again.
    if (inFlight.size > 0) {
      compute.cancel();
      for (const o of inFlight) pending.add(o);
      inFlight.clear();
    }
    clearTimeout(timer);
    cancelIdle();
    timer = setTimeout(() => (cancelIdle = whenIdle(runSlow)), SLOW_DELAY_MS);
  };
  show(store.get());
  const unsubscribe = store.subscribe(show);
  return () => {
    unsubscribe();
    clearTimeout(timer);
    cancelIdle();
    compute.dispose();
  };
}
