/**
 * Runs the beyond-the-paper figures' slow jobs (beyond-jobs.ts) in a Web Worker, so that a figure's computation never blocks a
 * dragged slider; `cancel` stops a computation whose settings are stale by ending the worker (a new one
 * starts with the next job). Where no worker can start, the jobs run on the main thread after a task.
 */
import { runJob, type JobAnswer, type JobArgs, type JobName, type JobResult } from './beyond-jobs.ts';

/** The rejection of a job stopped by `cancel` or `dispose`. */
export class Cancelled extends Error {
  constructor() {
    super('cancelled');
    this.name = 'Cancelled';
  }
}

/** A job runner owned by one figure. */
export interface Compute {
  run<K extends JobName>(name: K, args: JobArgs<K>): Promise<JobResult<K>>;
  /** Rejects the jobs in flight with Cancelled and stops their work. */
  cancel(): void;
  dispose(): void;
}

interface Job {
  name: JobName;
  args: unknown;
  resolve(v: unknown): void;
  reject(e: unknown): void;
}

/** The worker of beyond-worker.ts (bundled by Vite as a module worker). */
function startWorker(): Worker {
  return new Worker(new URL('./beyond-worker.ts', import.meta.url), { type: 'module' });
}

/** A Compute over workers made by `makeWorker` (tests pass one that throws to get the main-thread path). */
export function createCompute(makeWorker: () => Worker = startWorker): Compute {
  let worker: Worker | null = null,
    broken = false,
    nextId = 0,
    generation = 0,
    disposed = false;
  const pending = new Map<number, Job>();

  /** Runs a job on the main thread after a task, unless cancelled meanwhile. */
  const runHere = (job: Job) => {
    const g = generation;
    setTimeout(() => {
      if (g !== generation) return job.reject(new Cancelled());
      try {
        job.resolve(runJob(job.name, job.args as never));
      } catch (err) {
        job.reject(err);
      }
    }, 0);
  };
  const stop = () => {
    worker?.terminate();
    worker = null;
  };
  const spawn = (): Worker | null => {
    if (worker || broken) return worker;
    try {
      worker = makeWorker();
    } catch {
      broken = true;
      return null;
    }
    worker.addEventListener('message', (e: MessageEvent<JobAnswer>) => {
      const a = e.data,
        job = pending.get(a.id);
      if (!job) return;
      pending.delete(a.id);
      if (a.ok) job.resolve(a.value);
      else job.reject(new Error(a.error));
    });
    // The worker could not load (e.g. a policy forbids it): run its jobs, and every later one, here.
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      broken = true;
      stop();
      const jobs = [...pending.values()];
      pending.clear();
      jobs.forEach(runHere);
    });
    return worker;
  };
  const cancel = () => {
    generation++;
    if (pending.size > 0) stop();
    const jobs = [...pending.values()];
    pending.clear();
    for (const j of jobs) j.reject(new Cancelled());
  };

  return {
    run<K extends JobName>(name: K, args: JobArgs<K>): Promise<JobResult<K>> {
      if (disposed) return Promise.reject(new Cancelled());
      return new Promise<JobResult<K>>((resolve, reject) => {
        const job: Job = { name, args, resolve, reject };
        const w = spawn();
        if (!w) return runHere(job);
        const id = ++nextId;
        pending.set(id, job);
        w.postMessage({ id, name, args });
      });
    },
    cancel,
    dispose() {
      disposed = true;
      cancel();
      stop();
    },
  };
}
