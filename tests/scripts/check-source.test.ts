import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { afterEach, describe, expect, it } from 'vitest';
import { checkSource, findCycles, importGraph, moduleFacts } from '../../scripts/check-source.ts';

/** A source tree from `files` (path → text) in a fresh temporary folder. */
function tree(files: Record<string, string>): string {
  const dir = mkdtempSync(join(tmpdir(), 'check-source-'));
  for (const [path, text] of Object.entries(files)) {
    mkdirSync(dirname(join(dir, path)), { recursive: true });
    writeFileSync(join(dir, path), text);
  }
  made.push(dir);
  return dir;
}
const made: string[] = [];
afterEach(() => made.splice(0).forEach((d) => rmSync(d, { recursive: true, force: true })));

describe('the source check', () => {
  it('finds a planted cycle through a dynamic import and prints its path', () => {
    const dir = tree({
      'ui/mount.ts': "import { rows } from '../figures/registry.ts';\nexport const m = rows;\n",
      'figures/registry.ts': "export const rows = [() => import('../plots/view.ts')];\n",
      'plots/view.ts': "import { m } from '../ui/mount.ts';\nexport const v = m;\n",
      'plots/leaf.ts': 'export const x = 1;\n',
    });
    expect(checkSource(dir)).toEqual([
      'import cycle: figures/registry.ts -> plots/view.ts -> ui/mount.ts -> figures/registry.ts',
    ]);
  });

  it('passes the same tree once the view no longer imports back', () => {
    const dir = tree({
      'ui/mount.ts': "import { rows } from '../figures/registry.ts';\nexport const m = rows;\n",
      'figures/registry.ts': "export const rows = [() => import('../plots/view.ts')];\n",
      'plots/view.ts': "import { showMessage } from '../ui/message.ts';\nexport const v = showMessage;\n",
      'ui/message.ts': 'export const showMessage = 1;\n',
    });
    expect(checkSource(dir)).toEqual([]);
  });

  it('does not count type-only imports as edges, but counts re-exports', () => {
    expect(
      moduleFacts('a.ts', "import type { T } from './b.ts';\nimport { type U } from './c.ts';").imports,
    ).toEqual([]);
    expect(
      moduleFacts('a.ts', "import { type U, v } from './c.ts';\nexport * from './d.ts';\nimport './e.css';")
        .imports,
    ).toEqual(['./c.ts', './d.ts', './e.css']);
    const graph = importGraph(
      new Map([
        ['a.ts', "import type { B } from './b.ts';\nexport const a = 1;"],
        ['b.ts', "import { a } from './a.ts';\nexport type B = typeof a;"],
      ]),
    );
    expect(findCycles(graph)).toEqual([]);
  });

  it('reports a file outside embed/ that imports from embed/, and a function over the limit', () => {
    const long = `/** Big. */\nexport function big() {\n${'  void 0;\n'.repeat(90)}}\n`;
    const dir = tree({
      'embed/main.ts': "import { m } from '../ui/mount.ts';\nexport const e = m;\n",
      'ui/mount.ts': 'export const m = 1;\n',
      'ui/describe.ts': "import { e } from '../embed/main.ts';\nexport const d = e;\n",
      'ui/long.ts': long,
    });
    expect(checkSource(dir)).toEqual([
      "imports the embed page's folder (only its entry may use it): ui/describe.ts -> embed/main.ts",
      'function over 80 lines: ui/long.ts:2 big (92 lines)',
    ]);
  });

  it('asks every exported function for a one-line JSDoc, and nothing of the rest', () => {
    const dir = tree({
      'math/a.ts': [
        '/** One line. */',
        'export function good(): number {',
        '  return 1;',
        '}',
        '/**',
        ' * Still one line, written on three.',
        ' */',
        'export const arrow = (): number => 2;',
        'export function bare(): number {',
        '  return 3;',
        '}',
        '/**',
        ' * First line,',
        ' * and a second.',
        ' */',
        'export const two = function (): number {',
        '  return 4;',
        '};',
        'function inner(): number {',
        '  return 5;',
        '}',
        'export const value = inner();',
        '',
      ].join('\n'),
    });
    expect(checkSource(dir)).toEqual([
      'exported function without a JSDoc: math/a.ts:9 bare',
      "exported function's JSDoc is 2 lines, not one: math/a.ts:16 two",
    ]);
  });
});
