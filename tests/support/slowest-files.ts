/** A vitest reporter that prints, after a run, the test files that took longest (import + tests). */
import type { Reporter, TestModule } from 'vitest/node';

/** How many files it lists: 8, or $SLOWEST_FILES (a number, or `all`). */
const SHOWN = process.env.SLOWEST_FILES === 'all' ? Infinity : Number(process.env.SLOWEST_FILES) || 8;

export default class SlowestFiles implements Reporter {
  onTestRunEnd(modules: ReadonlyArray<TestModule>): void {
    const rows = modules
      .map((m) => {
        const d = m.diagnostic();
        return { file: m.relativeModuleId, project: m.project.name, ms: d.collectDuration + d.duration };
      })
      .sort((a, b) => b.ms - a.ms)
      .slice(0, SHOWN);
    if (rows.length === 0) return;
    const lines = rows.map((r) => `  ${(r.ms / 1000).toFixed(1).padStart(6)} s  ${r.file} (${r.project})`);
    process.stdout.write(`\nSlowest test files:\n${lines.join('\n')}\n`);
  }
}
