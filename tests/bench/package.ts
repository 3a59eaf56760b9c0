/**
 * Size benchmark of the npm package: `npm pack` (from a copy of the working tree, tests/package/pack.ts)
 * installed offline into a fresh project, then the tarball's size, the installed size, the packages the
 * install added, the gzip size of the ES module bundle, and what a consumer's Vite build keeps of it for
 * `requiredF` alone, beside the same build importing every export (the baseline, measured in this run).
 * Goals (issue 12's): tarball under 60 kB (a fifth of it the README), one package added, `requiredF` alone under 1 kB gzip.
 */
import { readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { gzipSync } from 'node:zlib';
import { bundleInProject, folderSize, installInTemp, packInTemp, tempDir } from '../package/pack.ts';

const kB = (bytes: number) => `${(bytes / 1000).toFixed(1)} kB`;

/** Runs the package benchmark and prints it; returns whether every goal held. */
export async function benchPackage(): Promise<boolean> {
  const dir = tempDir('renh-bench-package-');
  try {
    const packed = packInTemp(dir);
    const installed = installInTemp(dir, packed.tarball);
    const gzipOf = (name: string) =>
      gzipSync(readFileSync(join(installed.packageDir, 'dist-lib', name)), { level: 9 }).length;
    const esm = readFileSync(join(installed.packageDir, 'dist-lib', 'index.js'));
    const alone = await bundleInProject(
      installed.dir,
      'required-f-alone',
      `import { requiredF } from 're-vs-nh';\nconsole.log(requiredF(10));\n`,
    );
    const everything = await bundleInProject(
      installed.dir,
      'everything',
      `import * as lib from 're-vs-nh';\nconsole.log(Object.values(lib).length);\n`,
    );
    console.log(
      `  tarball: ${kB(packed.size)} (${packed.files.length} files, ${kB(packed.unpackedSize)} unpacked); ` +
        `installed: ${kB(folderSize(installed.packageDir))} in node_modules/re-vs-nh`,
    );
    console.log(
      `  ES module bundle dist-lib/index.js: ${kB(esm.length)}, ${kB(gzipOf('index.js'))} gzip; ` +
        `dist-lib/glsl.js: ${kB(gzipOf('glsl.js'))} gzip`,
    );
    console.log(
      `  a consumer's Vite build (minified): requiredF alone ${alone.bytes} B, ${alone.gzip} B gzip; ` +
        `every export ${kB(everything.bytes)}, ${kB(everything.gzip)} gzip (baseline)`,
    );
    const checks: [boolean, string][] = [
      [packed.size < 60_000, `tarball ${kB(packed.size)} (goal under 60 kB)`],
      [installed.added === 1, `installing it added ${installed.added} package(s) (goal 1)`],
      [
        alone.gzip < 1000,
        `requiredF alone ${alone.gzip} B gzip, vs ${everything.gzip} B for everything (goal under 1 kB)`,
      ],
    ];
    for (const [pass, text] of checks) console.log(`${pass ? 'PASS' : 'FAIL'}  ${text}`);
    return checks.every(([pass]) => pass);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  process.exitCode = (await benchPackage()) ? 0 : 1;
}
