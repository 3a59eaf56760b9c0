/**
 * The checks `npm test` runs besides Vitest, side by side (each is one process; on a 2-core machine two at
 * a time take about half as long as one after another): the source check, the type checker, the linter
 * and the formatter. Prints each one's output under its name, then a line per check; exits 1 if any failed.
 * Run: `npm run check:static`.
 */
import { spawn } from 'node:child_process';
import { availableParallelism } from 'node:os';
import { normalize } from 'node:path';

/** Each check: its name and its command (the package's own scripts). */
export const CHECKS: readonly (readonly [string, string])[] = [
  ['eslint', 'npm run -s lint'],
  ['tsc', 'npm run -s typecheck'],
  ['prettier', 'npm run -s format:check'],
  ['check-source', 'npm run -s check:source'],
];

/** Runs `command` in a shell; resolves with its exit code and everything it printed. */
function run(command: string): Promise<{ code: number; output: string }> {
  return new Promise((resolve) => {
    const child = spawn(command, { shell: true, stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (d: Buffer) => (output += d.toString()));
    child.stderr.on('data', (d: Buffer) => (output += d.toString()));
    child.on('close', (code) => resolve({ code: code ?? 1, output }));
  });
}

/** Runs `checks`, `width` at a time, longest first as listed; resolves with the names of those that failed. */
export async function runChecks(
  checks: readonly (readonly [string, string])[],
  width = Math.max(2, availableParallelism()),
): Promise<string[]> {
  const queue = [...checks];
  const failed: string[] = [];
  const worker = async () => {
    for (let next = queue.shift(); next; next = queue.shift()) {
      const [name, command] = next;
      const t0 = performance.now();
      const { code, output } = await run(command);
      const s = ((performance.now() - t0) / 1000).toFixed(1);
      process.stdout.write(
        `\n── ${name} (${command}): ${code === 0 ? 'ok' : `FAILED, exit ${code}`}, ${s} s\n${output}`,
      );
      if (code !== 0) failed.push(name);
    }
  };
  await Promise.all(Array.from({ length: Math.min(width, checks.length) }, worker));
  return failed;
}

if (process.argv[1] && normalize(process.argv[1]) === normalize(import.meta.filename)) {
  const failed = await runChecks(CHECKS);
  if (failed.length > 0) {
    console.error(`\nstatic checks failed: ${failed.join(', ')}`);
    process.exit(1);
  }
  console.log(`\nstatic checks passed: ${CHECKS.map(([n]) => n).join(', ')}`);
}
