/**
 * A busy flag that merges redraw requests (as in Red Blob Games' mapgen4): while a draw is in flight,
 * any number of requests become one more draw, which reads the newest state when it starts. So a dragged
 * slider never queues a backlog of stale Plotly updates. With `pacing`, the draws of a drag (requests
 * closer than `quietMs` to the previous one or to the end of the last draw) also wait for a pause, at
 * most `maxWaitMs` after the last draw (Infinity: until the drag settles; a request while `held` says a
 * slider is held is one of a drag's too, the first included), so that a slow plot leaves the
 * frames in between to other views; `onWaiting` hears when such a wait starts and when the draw that
 * ends it is done (the figure marks itself as updating meanwhile).
 */

/** A runner of `draw`: `request` asks for a draw, `idle` resolves once no draw is running or pending. */
export interface RedrawRunner {
  request(): void;
  idle(): Promise<void>;
  dispose(): void;
}

/** How draws are paced during a drag; `now` and `sleep` are for tests. */
export interface Pacing {
  quietMs: number;
  maxWaitMs: number;
  /** Whether a control is held (a slider under the pointer): a request then is part of a drag. */
  held?: () => boolean;
  /** Called with true when a draw is held back for a pause, and with false once no draw is pending. */
  onWaiting?: (waiting: boolean) => void;
  now?: () => number;
  sleep?: (ms: number) => Promise<void>;
}

/** Runs `draw` at most once at a time, coalescing requests made meanwhile; errors go to `onError`. */
export function createRedrawRunner(
  draw: () => Promise<void>,
  onError: (err: unknown) => void,
  pacing?: Pacing,
): RedrawRunner {
  const now = pacing?.now ?? (() => performance.now());
  const sleep = pacing?.sleep ?? ((ms: number) => new Promise<void>((r) => setTimeout(r, ms)));
  let busy = false,
    dirty = false,
    disposed = false,
    burst = false,
    waiting = false;
  let lastRequest = -Infinity,
    lastDraw = -Infinity;
  let waiters: (() => void)[] = [];
  const settle = () => {
    const w = waiters;
    waiters = [];
    for (const resolve of w) resolve();
  };
  /** During a drag, waits until requests pause for quietMs or maxWaitMs have passed since the last draw. */
  const pace = async () => {
    while (pacing && !disposed) {
      const t = now(),
        quiet = t - lastRequest,
        left = Number.isFinite(pacing.maxWaitMs) ? pacing.maxWaitMs - (t - lastDraw) : Infinity;
      if (quiet >= pacing.quietMs || left <= 0) break;
      await sleep(Math.min(pacing.quietMs - quiet, left));
    }
  };
  const loop = async () => {
    busy = true;
    while (dirty && !disposed) {
      if (burst) await pace();
      if (disposed) break;
      dirty = false;
      burst = false;
      try {
        await draw();
      } catch (err) {
        if (!disposed) onError(err);
      }
      lastDraw = now();
    }
    busy = false;
    if (waiting) {
      waiting = false;
      if (!disposed) pacing?.onWaiting?.(false);
    }
    settle();
  };
  return {
    request() {
      if (disposed) return;
      const t = now();
      // Part of a drag: made while a slider is held, close to the previous request, or close to the end of
      // the last draw (input that queued up while a draw held the main thread arrives just after it).
      const near = (at: number) => t - at < (pacing?.quietMs ?? 0);
      if (pacing && (pacing.held?.() === true || busy || near(lastRequest) || near(lastDraw))) burst = true;
      if (burst && !waiting) {
        waiting = true;
        pacing?.onWaiting?.(true);
      }
      lastRequest = t;
      dirty = true;
      if (!busy) void loop();
    },
    idle() {
      return busy || dirty ? new Promise((resolve) => waiters.push(resolve)) : Promise.resolve();
    },
    dispose() {
      disposed = true;
      dirty = false;
      if (!busy) settle();
    },
  };
}
