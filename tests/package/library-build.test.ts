/**
 * The library build (`npm run build:lib`) as another project would use it: the built ES module through
 * the package's `exports` entry, and its .d.ts types through a type-checked consumer.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import * as source from '../../src/math/index.ts';

const root = resolve(import.meta.dirname, '../..');
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';

interface Exports {
  exports: { './math': { types: string; import: string } };
}

let lib: typeof source;
const entry = (JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as Exports).exports['./math'];

beforeAll(() => {
  execFileSync(npm, ['run', '-s', 'build:lib'], { cwd: root, stdio: 'pipe' });
}, 120_000);

describe('the library build', () => {
  it('exports the public API from the built module, computing what the source computes', async () => {
    lib = (await import(pathToFileURL(join(root, entry.import)).href)) as typeof source;
    for (const name of ['requiredF', 'coplanarPixelError', 'maxPixelError', 'errorSurface'] as const) {
      expect(typeof lib[name]).toBe('function');
    }
    expect(lib.requiredF(60)).toBe(source.requiredF(60));
    expect(lib.coplanarPixelError(40, 5)).toBe(source.coplanarPixelError(40, 5));
    expect(lib.maxPixelError(120, 10)).toEqual(source.maxPixelError(120, 10));
    const a = lib.errorSurface({ leDeg: 60, r: 20, nPhi: 31, nTheta: 29 });
    const b = source.errorSurface({ leDeg: 60, r: 20, nPhi: 31, nTheta: 29 });
    expect(a.z).toEqual(b.z);
    expect(() => lib.requiredF(Number.NaN)).toThrow(RangeError);
  });

  it('ships types that a strict TypeScript consumer compiles against', () => {
    const dir = mkdtempSync(join(tmpdir(), 'renh-lib-'));
    try {
      const types = join(root, entry.types).replaceAll('\\', '/');
      writeFileSync(
        join(dir, 'consumer.ts'),
        `import { maxPixelError, errorSurface, type MaxError } from '${types.replace(/\.d\.ts$/, '.js')}';\n` +
          `const m: MaxError = maxPixelError(90, 10);\n` +
          `const s = errorSurface({ leDeg: 90, r: 10, nPhi: 3, nTheta: 3 });\n` +
          `const z: Float32Array = s.z;\n` +
          `// @ts-expect-error: the exponent is a number\n` +
          `maxPixelError(90, '10');\n` +
          `export { m, z };\n`,
      );
      const tsc = join(root, 'node_modules', 'typescript', 'bin', 'tsc');
      execFileSync(
        process.execPath,
        [
          tsc,
          '--noEmit',
          '--strict',
          '--module',
          'nodenext',
          '--target',
          'es2022',
          '--skipLibCheck',
          'false',
          join(dir, 'consumer.ts'),
        ],
        { cwd: dir, stdio: 'pipe' },
      );
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
