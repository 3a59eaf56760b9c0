import { describe, expect, it } from 'vitest';
import { defaultState, type ParamName } from '../../src/state/params.ts';
import { createStore } from '../../src/state/store.ts';

/** A store whose scheduled flushes run only when the test says so. */
function manualStore() {
  const queue: (() => void)[] = [];
  const store = createStore(defaultState(), (cb) => queue.push(cb));
  return { store, frame: () => queue.splice(0).forEach((cb) => cb()), queued: () => queue.length };
}

describe('createStore', () => {
  it('merges the changes of one frame into one notification with every changed name', () => {
    const { store, frame, queued } = manualStore();
    const calls: [number, ParamName[]][] = [];
    store.subscribe((s, changed) => calls.push([s.le, [...changed]]));
    store.set({ le: 10 });
    store.set({ le: 20, r: 5 });
    store.set({ f: 4 }); // unchanged: not reported
    expect(queued()).toBe(1);
    expect(calls).toEqual([]);
    frame();
    expect(calls).toEqual([[20, ['le', 'r']]]);
  });

  it('does not notify when nothing changed, and stops after unsubscribe', () => {
    const { store, frame, queued } = manualStore();
    let n = 0;
    const off = store.subscribe(() => n++);
    store.set({ le: defaultState().le });
    expect(queued()).toBe(0);
    store.set({ le: 1 });
    frame();
    off();
    store.set({ le: 2 });
    frame();
    expect(n).toBe(1);
    expect(store.get().le).toBe(2);
  });

  it('never mutates a state object a view was given', () => {
    const { store } = manualStore();
    const before = store.get();
    store.set({ r: 99 });
    expect(before.r).toBe(defaultState().r);
    expect(store.get().r).toBe(99);
  });
});
