/**
 * The package as `npm pack` makes it, and installed as an engineer would, all in temporary folders: the
 * working tree is copied (its tracked and unignored files) beside a link to its node_modules, so that
 * prepack's build writes nothing here; the tarball is installed offline, with a fresh npm cache, into a
 * fresh project outside the repo, where Node cannot reach the repo's node_modules.
 */
import { execFileSync } from 'node:child_process';
import {
  cpSync,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  readFileSync,
  statSync,
  symlinkSync,
  writeFileSync,
} from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

export const ROOT = resolve(import.meta.dirname, '../..');
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';

/** What `npm pack --json` reports for one tarball (sizes in bytes). */
export interface Packed {
  tarball: string;
  /** The tarball's size. */
  size: number;
  /** The files' total size, unpacked. */
  unpackedSize: number;
  /** The paths in the tarball, sorted. */
  files: string[];
}

/** A project with the tarball installed: its folder, what `npm install --json` added, the package's folder. */
export interface Installed {
  dir: string;
  added: number;
  packageDir: string;
}

/**
 * Runs npm with `args` in `cwd`, returning its standard output (its scripts' output goes to stderr), in
 * this environment less the npm_* variables of an npm that runs us (`npm run -s` would silence `--json`).
 */
function npm(cwd: string, args: string[], env: NodeJS.ProcessEnv = {}): string {
  const outer = Object.entries(process.env).filter(([key]) => !key.toLowerCase().startsWith('npm_'));
  return execFileSync(NPM, args, {
    cwd,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'pipe'],
    env: { ...Object.fromEntries(outer), ...env },
  });
}

/** A fresh temporary folder. */
export function tempDir(prefix: string): string {
  return mkdtempSync(join(tmpdir(), prefix));
}

/** Copies the working tree into `dir/source` and packs it into `dir/pack` (prepack builds there). */
export function packInTemp(dir: string): Packed {
  const source = join(dir, 'source');
  const out = join(dir, 'pack');
  mkdirSync(out, { recursive: true });
  const listed = execFileSync('git', ['ls-files', '--cached', '--others', '--exclude-standard', '-z'], {
    cwd: ROOT,
    encoding: 'utf8',
  });
  for (const path of listed.split('\0')) {
    if (!path || !existsSync(join(ROOT, path))) continue;
    mkdirSync(dirname(join(source, path)), { recursive: true });
    cpSync(join(ROOT, path), join(source, path));
  }
  symlinkSync(join(ROOT, 'node_modules'), join(source, 'node_modules'), 'dir');
  const [report] = JSON.parse(npm(source, ['pack', '--json', '--pack-destination', out])) as {
    filename: string;
    size: number;
    unpackedSize: number;
    files: { path: string }[];
  }[];
  if (!report) throw new Error('npm pack reported no tarball');
  return {
    tarball: join(out, report.filename),
    size: report.size,
    unpackedSize: report.unpackedSize,
    files: report.files.map((f) => f.path).sort(),
  };
}

/** Installs `tarball` into a fresh project `dir/consumer`, offline with an empty npm cache. */
export function installInTemp(dir: string, tarball: string): Installed {
  const project = join(dir, 'consumer');
  mkdirSync(project, { recursive: true });
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true }, null, 2));
  const report = JSON.parse(
    npm(project, ['install', '--json', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball], {
      npm_config_cache: join(dir, 'npm-cache'),
    }),
  ) as { added?: number };
  return { dir: project, added: report.added ?? 0, packageDir: join(project, 'node_modules', 're-vs-nh') };
}

/** The total size in bytes of the files under `dir`. */
export function folderSize(dir: string): number {
  let total = 0;
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    total += entry.isDirectory() ? folderSize(path) : statSync(path).size;
  }
  return total;
}

/** A bundle a consumer's bundler made: its minified text, its size and its gzip size in bytes. */
export interface Bundle {
  file: string;
  text: string;
  bytes: number;
  gzip: number;
}

/**
 * Bundles `code` (an ES module in `project`, e.g. one import and a use of it) with Vite as a consumer's
 * app would, minified, into `project/NAME/`: what is left of the package is what tree-shaking kept.
 */
export async function bundleInProject(project: string, name: string, code: string): Promise<Bundle> {
  const entry = join(project, `${name}.mjs`);
  writeFileSync(entry, code);
  const outDir = join(project, name);
  await build({
    configFile: false,
    root: project,
    logLevel: 'warn',
    build: {
      outDir,
      emptyOutDir: true,
      minify: true,
      lib: { entry, formats: ['es'], fileName: () => 'bundle.js' },
    },
  });
  const file = join(outDir, 'bundle.js');
  const text = readFileSync(file, 'utf8');
  return { file, text, bytes: Buffer.byteLength(text), gzip: gzipSync(text, { level: 9 }).length };
}
