import { describe, expect, it } from 'vitest';
import { runJob } from '../../src/plots/beyond-jobs.ts';
import { Cancelled, createCompute } from '../../src/plots/beyond-compute.ts';

const P = { le: 90, r: 10, f: 4, cutoff: false, eyeDist: 5, lightDist: Infinity };

/** A stand-in Worker: records posts; the test answers, fails or checks termination by hand. */
class FakeWorker extends EventTarget {
  posted: { id: number; name: string; args: unknown }[] = [];
  terminated = false;
  postMessage(m: { id: number; name: string; args: unknown }) {
    this.posted.push(m);
  }
  terminate() {
    this.terminated = true;
  }
  answer(value: unknown, k = 0) {
    const id = this.posted[k]?.id;
    this.dispatchEvent(Object.assign(new Event('message'), { data: { id, ok: true, value } }));
  }
  fail() {
    this.dispatchEvent(new Event('error', { cancelable: true }));
  }
}

describe('createCompute (issue 6 figures’ jobs off the main thread)', () => {
  it('without a worker runs the job on the main thread, with the same result as runJob', async () => {
    const c = createCompute(() => {
      throw new Error('no Worker here');
    });
    expect(await c.run('finiteSurface', P)).toEqual(runJob('finiteSurface', P));
    c.dispose();
  });

  it('routes answers to their jobs; cancel rejects the jobs in flight and ends the worker', async () => {
    const workers: FakeWorker[] = [];
    const c = createCompute(() => {
      const w = new FakeWorker();
      workers.push(w);
      return w as unknown as Worker;
    });
    const a = c.run('bestFactorCurves', [10]);
    expect(workers[0]?.posted[0]?.name).toBe('bestFactorCurves');
    workers[0]?.answer('done');
    expect(await a).toBe('done');
    const b = c.run('bestFactorCurves', [10]);
    c.cancel();
    await expect(b).rejects.toBeInstanceOf(Cancelled);
    expect(workers[0]?.terminated).toBe(true);
    // The next job starts a new worker.
    void c.run('bestFactorCurves', [10]).catch(() => {});
    expect(workers).toHaveLength(2);
    c.dispose();
    await expect(c.run('bestFactorCurves', [10])).rejects.toBeInstanceOf(Cancelled);
  });

  it('a worker that cannot load hands its jobs to the main thread', async () => {
    const w = new FakeWorker();
    const c = createCompute(() => w as unknown as Worker);
    const job = c.run('finiteSurface', P);
    w.fail();
    expect(await job).toEqual(runJob('finiteSurface', P));
    c.dispose();
  });

  it('passes on the math module’s errors', async () => {
    const c = createCompute(() => {
      throw new Error('no Worker here');
    });
    await expect(c.run('finiteSurface', { ...P, eyeDist: 0.5 })).rejects.toThrow(/eyeDist/);
    c.dispose();
  });
});
