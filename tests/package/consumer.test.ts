/**
 * The package as an engineer gets it: `npm pack` (one pack, shared by every case) installed into a fresh
 * project outside the repo (pack.ts), then used from an ES module, a CommonJS script, strict TypeScript
 * under node16, nodenext and bundler resolution, the README's Vitest example, a bundler and a page loading
 * the ES modules from a static path. Every number is compared with the math module run here.
 */
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { extname, join, normalize, sep } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import * as glsl from '../../src/glsl/index.ts';
import * as math from '../../src/math/index.ts';
import { launch } from '../support/browser.ts';
import {
  bundleInProject,
  installInTemp,
  packInTemp,
  ROOT,
  tempDir,
  type Installed,
  type Packed,
} from './pack.ts';

const SLOW = 240_000;

/** What each consumer prints: the two numbers, one bad input's error, and where the package resolved. */
interface Printed {
  requiredF: number;
  maxPixelError: number;
  coplanarPixelError: number;
  surface: { float32: boolean; z: number[] };
  error: { isRangeError: boolean; name: string; message: string };
  sameAsMath: boolean;
  glslAll: string;
  resolved: string;
}

/** A small Figure 5 surface, compared sample by sample. */
const SURFACE = { leDeg: 60, r: 20, nPhi: 31, nTheta: 29 };

/** The same, computed by the math module in this process. */
function expected() {
  let message = '';
  try {
    math.requiredF(Number.NaN);
  } catch (e) {
    message = (e as Error).message;
  }
  return {
    requiredF: math.requiredF(10),
    maxPixelError: math.maxPixelError(90, 10).value,
    coplanarPixelError: math.coplanarPixelError(40, 5),
    // As the consumers print it: JSON writes −0 as 0.
    z: JSON.parse(JSON.stringify(Array.from(math.errorSurface(SURFACE).z))) as number[],
    message,
  };
}

/** Checks one consumer's printout against the math module and the installed package's folder. */
function expectSameAsHere(got: Printed, packageDir: string) {
  const want = expected();
  expect(got.requiredF).toBe(want.requiredF);
  expect(got.maxPixelError).toBe(want.maxPixelError);
  expect(got.coplanarPixelError).toBe(want.coplanarPixelError);
  expect(got.surface).toEqual({ float32: true, z: want.z });
  expect(got.error).toEqual({ isRangeError: true, name: 'RangeError', message: want.message });
  expect(want.message).toMatch(/^rho /);
  expect(got.sameAsMath).toBe(true);
  expect(got.glslAll).toBe(glsl.all);
  expect(normalize(got.resolved).startsWith(packageDir + sep)).toBe(true);
}

/** The body both scripts share, after `lib`, `sub` (re-vs-nh/math) and `glsl` are loaded and `where` set. */
const REPORT = `
let error;
try {
  lib.requiredF(Number.NaN);
} catch (e) {
  error = { isRangeError: e instanceof RangeError, name: e.name, message: e.message };
}
const z = lib.errorSurface(${JSON.stringify(SURFACE)}).z;
console.log(JSON.stringify({
  requiredF: lib.requiredF(10),
  maxPixelError: lib.maxPixelError(90, 10).value,
  coplanarPixelError: lib.coplanarPixelError(40, 5),
  surface: { float32: z instanceof Float32Array, z: Array.from(z) },
  error,
  sameAsMath: sub.requiredF === lib.requiredF,
  glslAll: glsl.all,
  resolved: where,
}));
`;

/** A TypeScript consumer of the API and the GLSL entry; each @ts-expect-error must be an error. */
const TYPED = `import { errorSurface, maxPixelError, requiredF, unit, vec3, type ErrorSurface, type MaxError, type Vec3 } from 're-vs-nh';
import * as math from 're-vs-nh/math';
import { all, BLINN_PHONG_KIND, pixelError } from 're-vs-nh/glsl';
const f: number = requiredF(10);
const m: MaxError = maxPixelError(90, 10, 4, true);
const s: ErrorSurface = errorSurface({ leDeg: 90, r: 10, nPhi: 3, nTheta: 3 });
const z: Float32Array = s.z;
const phi: Float64Array = s.phiDeg;
const n: Vec3 = unit(vec3.create(), 'N', [1, 1, 0]);
const same: typeof requiredF = math.requiredF;
const kind: number = BLINN_PHONG_KIND.brdf;
const source: string = all + pixelError;
// @ts-expect-error: the exponent is a number
maxPixelError(90, '10');
// @ts-expect-error: a GLSL chunk is a string, not a function
pixelError(0.9, 0.9, 10, 4, 1, false);
// @ts-expect-error: z is a Float32Array, not a number[]
const zs: number[] = s.z;
// @ts-expect-error: there is no such kind
BLINN_PHONG_KIND.phong;
export { f, m, z, phi, n, same, kind, source, zs };
`;

let dir: string, packed: Packed, installed: Installed;
beforeAll(() => {
  dir = tempDir('renh-package-');
  packed = packInTemp(dir);
  installed = installInTemp(dir, packed.tarball);
}, SLOW);
afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/** Runs `node file` in the consumer project and parses what it printed. */
function runNode(file: string): Printed {
  return JSON.parse(
    execFileSync(process.execPath, [file], { cwd: installed.dir, encoding: 'utf8' }),
  ) as Printed;
}

describe('the packed package', () => {
  it('holds the built modules, their types, README, LICENSE and package.json only, under 60 kB', () => {
    expect(packed.files).toEqual(
      [
        'LICENSE',
        'README.md',
        'package.json',
        ...['index', 'glsl'].flatMap((name) =>
          ['js', 'cjs', 'd.ts', 'd.cts'].map((ext) => `dist-lib/${name}.${ext}`),
        ),
      ].sort(),
    );
    // Issue 12's goal. The README travels in the package (a fifth of it), and each format's declarations
    // once (the .d.ts files re-export the .d.cts ones): a README that outgrows the budget moves detail to
    // CONTRIBUTING.md or PERFORMANCE.md.
    expect(packed.size).toBeLessThan(60_000);
    for (const name of ['index.js', 'glsl.js']) {
      const text = readFileSync(join(installed.packageDir, 'dist-lib', name), 'utf8');
      expect(text, `${name} loads from a static path: it imports nothing`).not.toMatch(
        /^\s*import\b|\bimport\s*\(/m,
      );
    }
    const manifest = JSON.parse(readFileSync(join(installed.packageDir, 'package.json'), 'utf8')) as Record<
      string,
      unknown
    >;
    expect(manifest.license).toBe('MIT');
    // The site's own sources keep their side effects (Vite reads this field for them too); no file the
    // package ships is among them, so a bundler may drop any module of the package that it does not use.
    const withEffects = manifest.sideEffects as string[];
    expect(withEffects.length).toBeGreaterThan(0);
    for (const pattern of withEffects) {
      expect(pattern).toMatch(/^\.\/[\w/-]+\/\*\*$/);
      const under = pattern.slice(2, -2);
      expect(packed.files.filter((file) => file.startsWith(under))).toEqual([]);
    }
    expect(manifest.dependencies).toBeUndefined();
  });

  it('installs offline as one package and nothing else', () => {
    expect(installed.added).toBe(1);
    expect(readdirSync(join(installed.dir, 'node_modules')).filter((name) => !name.startsWith('.'))).toEqual([
      're-vs-nh',
    ]);
  });

  it('works from an ES module: import of ., ./math and ./glsl', () => {
    writeFileSync(
      join(installed.dir, 'consumer.mjs'),
      `import * as lib from 're-vs-nh';\nimport * as sub from 're-vs-nh/math';\nimport * as glsl from 're-vs-nh/glsl';\n` +
        `import { fileURLToPath } from 'node:url';\nconst where = fileURLToPath(import.meta.resolve('re-vs-nh'));\n${REPORT}`,
    );
    expectSameAsHere(runNode('consumer.mjs'), installed.packageDir);
  });

  it('works from CommonJS: require of ., ./math and ./glsl', () => {
    writeFileSync(
      join(installed.dir, 'consumer.cjs'),
      `const lib = require('re-vs-nh');\nconst sub = require('re-vs-nh/math');\nconst glsl = require('re-vs-nh/glsl');\n` +
        `const where = require.resolve('re-vs-nh');\n${REPORT}`,
    );
    const got = runNode('consumer.cjs');
    expectSameAsHere(got, installed.packageDir);
    expect(got.resolved.endsWith('.cjs')).toBe(true);
  });

  it(
    'type-checks strictly under node16 and nodenext (import and require types) and bundler resolution',
    () => {
      writeFileSync(join(installed.dir, 'api.mts'), TYPED);
      writeFileSync(join(installed.dir, 'api.cts'), TYPED);
      writeFileSync(join(installed.dir, 'api.ts'), TYPED);
      const strict = {
        target: 'es2022',
        lib: ['es2022'],
        types: [],
        strict: true,
        noEmit: true,
        skipLibCheck: false,
        exactOptionalPropertyTypes: true,
        noUncheckedIndexedAccess: true,
      };
      const configs = {
        node16: { module: 'node16', moduleResolution: 'node16', files: ['api.mts', 'api.cts'] },
        nodenext: { module: 'nodenext', moduleResolution: 'nodenext', files: ['api.mts', 'api.cts'] },
        bundler: { module: 'preserve', moduleResolution: 'bundler', files: ['api.ts'] },
      };
      const tsc = join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');
      for (const [name, { files, ...options }] of Object.entries(configs)) {
        const config = join(installed.dir, `tsconfig.${name}.json`);
        writeFileSync(config, JSON.stringify({ compilerOptions: { ...strict, ...options }, files }));
        const listed = execFileSync(process.execPath, [tsc, '-p', config, '--listFiles'], {
          cwd: installed.dir,
          encoding: 'utf8',
        });
        // require reads the .d.cts files; import reads the .d.ts ones, which re-export them, so every
        // resolution reads both (and a .d.ts that declared the API itself would show up here as a missing .d.cts).
        const types = listed
          .split('\n')
          .filter((line) => line.startsWith(installed.packageDir))
          .map((line) => line.slice(installed.packageDir.length + 1))
          .sort();
        expect(types, name).toEqual(
          ['glsl', 'index'].flatMap((n) => ['d.cts', 'd.ts'].map((ext) => `dist-lib/${n}.${ext}`)),
        );
      }
    },
    SLOW,
  );

  it(
    "passes the README's Vitest example in the consumer's own Vitest run",
    () => {
      const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
      const example = /```ts\n(import \{ expect, test \} from 'vitest';\n[\s\S]*?)```/.exec(readme)?.[1];
      expect(example, 'the README has a Vitest example').toMatch(/from 're-vs-nh'/);
      writeFileSync(join(installed.dir, 'exponent.test.ts'), example as string);
      // Vitest itself comes from the repo (linked after the install was counted); the package does not.
      symlinkSync(join(ROOT, 'node_modules', 'vitest'), join(installed.dir, 'node_modules', 'vitest'), 'dir');
      const out = execFileSync(
        process.execPath,
        [
          join(ROOT, 'node_modules', 'vitest', 'vitest.mjs'),
          'run',
          '--root',
          installed.dir,
          'exponent.test.ts',
        ],
        { cwd: installed.dir, encoding: 'utf8', env: { ...outsideVitest(), CI: 'true', NO_COLOR: '1' } },
      );
      expect(out).toMatch(/Tests\s+1 passed \(1\)/);
    },
    SLOW,
  );

  it(
    'is tree-shaken by a bundler: requiredF alone keeps no other function and computes the same',
    async () => {
      const bundle = await bundleInProject(
        installed.dir,
        'only-required-f',
        `import { requiredF } from 're-vs-nh';\nconsole.log(JSON.stringify(requiredF(10)));\n`,
      );
      expect(bundle.text).toContain('rho must be');
      for (const other of ['nPhi', 'le must', 'Gauss', 'PAPER']) expect(bundle.text).not.toContain(other);
      const printed = execFileSync(process.execPath, [bundle.file], { encoding: 'utf8' });
      expect(JSON.parse(printed)).toBe(math.requiredF(10));
    },
    SLOW,
  );

  it(
    'loads in a page from a static path (<script type="module">), and its GLSL compiles in WebGL 2 and 1',
    async () => {
      writeFileSync(
        join(installed.dir, 'index.html'),
        `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">
<script type="module">
import * as lib from './node_modules/re-vs-nh/dist-lib/index.js';
import * as glsl from './node_modules/re-vs-nh/dist-lib/glsl.js';
const calls = 'pixelError(0.9, 0.95, 10.0, 4.0, 1.0, false) + cookTorrance(vec3(0.0, 0.6, 0.8), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), 0.3)' +
  ' + normalizedBlinnPhong(0.9, 40.0, 1) + threeJsBlinnPhong(0.9, 0.9, 40.0, 1.0) + normalizedPhong(0.9, 10.0) + ehDot(vec3(1.0, 0.0, 0.0), vec3(0.0, 0.0, 1.0))';
function compiles(version, source) {
  const gl = document.createElement('canvas').getContext(version === 2 ? 'webgl2' : 'webgl');
  if (!gl) return 'no context';
  const shader = gl.createShader(gl.FRAGMENT_SHADER);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  return gl.getShaderParameter(shader, gl.COMPILE_STATUS) ? 'ok' : gl.getShaderInfoLog(shader);
}
let error;
try { lib.requiredF(Number.NaN); } catch (e) { error = { isRangeError: e instanceof RangeError, name: e.name, message: e.message }; }
window.result = {
  requiredF: lib.requiredF(10),
  maxPixelError: lib.maxPixelError(90, 10).value,
  error,
  webgl2: compiles(2, '#version 300 es\\nprecision highp float;\\n' + glsl.all + '\\nout vec4 c;\\nvoid main() { c = vec4(' + calls + '); }\\n'),
  webgl1: compiles(1, 'precision highp float;\\n' + glsl.all + '\\nvoid main() { gl_FragColor = vec4(' + calls + '); }\\n'),
};
</script>`,
      );
      const server = await serveStatic(installed.dir);
      const browser = await launch();
      try {
        const page = await browser.context.newPage();
        const { port } = server.address() as AddressInfo;
        await page.goto(`http://127.0.0.1:${port}/index.html`);
        const got = (await page
          .waitForFunction(() => (window as unknown as { result?: unknown }).result, null, {
            timeout: 60_000,
          })
          .then((h) => h.jsonValue())) as Pick<Printed, 'requiredF' | 'maxPixelError' | 'error'> & {
          webgl2: string;
          webgl1: string;
        };
        const want = expected();
        expect(got.requiredF).toBe(want.requiredF);
        expect(got.maxPixelError).toBe(want.maxPixelError);
        expect(got.error).toEqual({ isRangeError: true, name: 'RangeError', message: want.message });
        expect(got.webgl2).toBe('ok');
        expect(got.webgl1).toBe('ok');
      } finally {
        await browser.close();
        await new Promise((done) => server.close(done));
      }
    },
    SLOW,
  );
});

/** This process's environment without the variables Vitest sets for its own workers. */
function outsideVitest(): NodeJS.ProcessEnv {
  return Object.fromEntries(Object.entries(process.env).filter(([key]) => !key.startsWith('VITEST')));
}

const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript' };

/** A static file server for `root` on a free loopback port (files only, no listing). */
function serveStatic(root: string): Promise<Server> {
  const server = createServer((req, res) => {
    const path = normalize(join(root, decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)));
    try {
      if (!path.startsWith(root + sep)) throw new Error('outside the root');
      const body = readFileSync(path);
      res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' }).end(body);
    } catch {
      res.writeHead(404).end();
    }
  });
  return new Promise((done) => server.listen(0, '127.0.0.1', () => done(server)));
}
