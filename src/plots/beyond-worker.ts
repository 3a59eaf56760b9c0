/** The Web Worker of the beyond-the-paper figures: runs the jobs of beyond-jobs.ts off the main thread. */
import { errorMessage } from '../ui/format.ts';
import { runJob, type JobAnswer, type JobRequest } from './beyond-jobs.ts';

addEventListener('message', (e: MessageEvent<JobRequest>) => {
  const { id, name, args } = e.data;
  let answer: JobAnswer;
  try {
    answer = { id, ok: true, value: runJob(name, args as never) };
  } catch (err) {
    answer = { id, ok: false, error: errorMessage(err) };
  }
  postMessage(answer);
});
