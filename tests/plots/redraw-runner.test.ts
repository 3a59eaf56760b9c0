import { describe, expect, it } from 'vitest';
import { createRedrawRunner } from '../../src/plots/redraw-runner.ts';

/** A draw that waits until released, recording the state it read when it started. */
function gatedDraw(read: () => number) {
  const seen: number[] = [];
  let release: (() => void) | null = null;
  const draw = () =>
    new Promise<void>((resolve) => {
      seen.push(read());
      release = resolve;
    });
  return { seen, draw, release: () => release?.() };
}

const tick = () => new Promise((r) => setTimeout(r, 0));

describe('createRedrawRunner (busy flag merging requests)', () => {
  it('merges requests made during a draw into one more draw of the newest state', async () => {
    let state = 0;
    const g = gatedDraw(() => state);
    const runner = createRedrawRunner(g.draw, () => {});
    runner.request();
    for (state = 1; state <= 5; state++) runner.request();
    state = 5;
    g.release();
    await tick();
    g.release();
    await runner.idle();
    expect(g.seen).toEqual([0, 5]);
  });

  it('sends errors to onError and keeps going', async () => {
    const errors: unknown[] = [];
    let n = 0;
    const runner = createRedrawRunner(
      () => (++n === 1 ? Promise.reject(new Error('boom')) : Promise.resolve()),
      (e) => errors.push(e),
    );
    runner.request();
    await runner.idle();
    runner.request();
    await runner.idle();
    expect(errors).toHaveLength(1);
    expect(n).toBe(2);
  });

  it('draws nothing after dispose, and idle still resolves', async () => {
    let n = 0;
    const runner = createRedrawRunner(
      () => Promise.resolve(void n++),
      () => {},
    );
    runner.dispose();
    runner.request();
    await runner.idle();
    expect(n).toBe(0);
  });

  it('with pacing, draws a lone request at once but holds a drag until it pauses', async () => {
    let t = 0;
    const sleeps: number[] = [];
    const drawsAt: number[] = [];
    const runner = createRedrawRunner(
      () => Promise.resolve(void drawsAt.push(t)),
      () => {},
      {
        quietMs: 150,
        maxWaitMs: 750,
        now: () => t,
        sleep: (ms) => {
          sleeps.push(ms);
          t += ms;
          return Promise.resolve();
        },
      },
    );
    t = 1000;
    runner.request();
    await runner.idle();
    expect(drawsAt).toEqual([1000]);
    t = 1040; // 40 ms after the last draw: part of a drag
    runner.request();
    await runner.idle();
    expect(drawsAt).toEqual([1000, 1190]);
    expect(sleeps).toEqual([150]);
    t = 5000; // long after: a lone change again
    runner.request();
    await runner.idle();
    expect(drawsAt.at(-1)).toBe(5000);
  });

  it('with pacing, holds even the first request while a slider is held, until the requests pause', async () => {
    let t = 1000,
      held = true;
    const drawsAt: number[] = [];
    const waiting: boolean[] = [];
    const runner = createRedrawRunner(
      () => Promise.resolve(void drawsAt.push(t)),
      () => {},
      {
        quietMs: 150,
        maxWaitMs: Infinity,
        held: () => held,
        onWaiting: (w) => waiting.push(w),
        now: () => t,
        sleep: (ms) => {
          t += ms;
          return Promise.resolve();
        },
      },
    );
    runner.request();
    await runner.idle();
    expect(drawsAt).toEqual([1150]);
    expect(waiting).toEqual([true, false]);
    held = false;
    t = 5000;
    runner.request();
    await runner.idle();
    expect(drawsAt.at(-1)).toBe(5000);
  });

  it('with maxWaitMs Infinity, a drag draws once, after it settles, and says it is waiting meanwhile', async () => {
    let t = 0;
    const drawsAt: number[] = [];
    const waiting: [number, boolean][] = [];
    const sleepers: { until: number; wake: () => void }[] = [];
    const runner = createRedrawRunner(
      () => Promise.resolve(void drawsAt.push(t)),
      () => {},
      {
        quietMs: 150,
        maxWaitMs: Infinity,
        onWaiting: (w) => waiting.push([t, w]),
        now: () => t,
        sleep: (ms) => new Promise<void>((wake) => sleepers.push({ until: t + ms, wake })),
      },
    );
    t = 1000;
    runner.request();
    await runner.idle();
    expect(waiting).toEqual([]); // a lone change draws at once, unmarked
    // A drag: a request every 16 ms for 3 s; the clock runs, the runner's sleeps wake when due.
    for (t = 1016; t <= 4000; t += 16) {
      runner.request();
      for (const s of sleepers.splice(0))
        if (s.until <= t) s.wake();
        else sleepers.push(s);
      await tick();
    }
    expect(drawsAt).toEqual([1000]); // nothing drawn during the drag
    t = 4000 + 150;
    for (const s of sleepers.splice(0)) s.wake();
    await tick();
    for (const s of sleepers.splice(0)) s.wake();
    await runner.idle();
    expect(drawsAt).toHaveLength(2);
    expect(drawsAt[1]).toBeGreaterThanOrEqual(4000 + 150 - 16);
    expect(waiting.map(([, w]) => w)).toEqual([true, false]);
    expect(waiting[0]?.[0]).toBe(1016);
  });
});
