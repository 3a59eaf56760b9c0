/**
 * The slow computations of the beyond-the-paper figures and of the article's slow live numbers, by name, so that they can run in a Web Worker
 * (beyond-worker.ts) or, without one, on the main thread (beyond-compute.ts). Arguments and results are
 * plain data (structured-cloneable).
 */
import { liveText } from '../article/live-numbers.ts';
import { bestFactorCurves, bestFactorPoint } from './best-factor-data.ts';
import { distanceSweep, finiteSurface } from './distance-data.ts';

/** Every job: its name and the function computing it. */
const JOBS = {
  bestFactorCurves,
  bestFactorPoint,
  distanceSweep,
  finiteSurface,
  liveText,
} as const;

export type JobName = keyof typeof JOBS;
export type JobArgs<K extends JobName> = Parameters<(typeof JOBS)[K]>[0];
export type JobResult<K extends JobName> = ReturnType<(typeof JOBS)[K]>;

/** A request to the worker, and its answer. */
export interface JobRequest {
  id: number;
  name: JobName;
  args: unknown;
}
export type JobAnswer = { id: number; ok: true; value: unknown } | { id: number; ok: false; error: string };

/** Runs job `name` on `args` (the beyond-the-paper figures); throws what the math module throws. */
export function runJob<K extends JobName>(name: K, args: JobArgs<K>): JobResult<K> {
  const job = JOBS[name] as (a: JobArgs<K>) => JobResult<K>;
  return job(args);
}
