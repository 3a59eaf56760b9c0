import { expect, it, vi } from 'vitest';
import { runChecks } from '../../scripts/static-checks.ts';

it('runs every check side by side and names the ones that failed, with their output', async () => {
  const out = vi.spyOn(process.stdout, 'write').mockImplementation(() => true);
  try {
    const failed = await runChecks(
      [
        ['passes', 'node -e "console.log(\'all good\')"'],
        ['fails', 'node -e "console.error(\'broken here\'); process.exit(3)"'],
        ['also passes', 'node -e ""'],
      ],
      2,
    );
    expect(failed).toEqual(['fails']);
    const printed = out.mock.calls.map((c) => String(c[0])).join('');
    expect(printed).toMatch(/── passes .*: ok/);
    expect(printed).toMatch(/── fails .*: FAILED, exit 3/);
    expect(printed).toContain('broken here');
    expect(printed).toContain('all good');
  } finally {
    out.mockRestore();
  }
});
