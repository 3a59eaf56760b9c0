/**
 * The built site for the browser benchmarks: dist/ rebuilt only when a source is newer, served by
 * `vite preview` on a free loopback port, with headless Chromium (tests/support/browser.ts).
 */
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { build, preview } from 'vite';
import { launch, type Browser } from '../support/browser.ts';

const ROOT = join(import.meta.dirname, '..', '..');

/** The newest modification time under `path` (a file or a directory), in ms; 0 when it is missing. */
function newest(path: string): number {
  const s = statSync(path, { throwIfNoEntry: false });
  if (!s) return 0;
  if (!s.isDirectory()) return s.mtimeMs;
  return Math.max(0, ...readdirSync(path).map((n) => newest(join(path, n))));
}

/** Builds dist/ unless it is newer than every source it is built from. */
async function ensureBuilt(): Promise<void> {
  const built = Math.min(newest(join(ROOT, 'dist', 'index.html')), newest(join(ROOT, 'dist', 'embed.html')));
  const sources = Math.max(
    ...[
      'src',
      'build',
      'vite-plugins',
      'public',
      'index.html',
      'embed.html',
      'vite.config.ts',
      'package.json',
    ].map((p) => newest(join(ROOT, p))),
  );
  if (built > sources) console.log('reusing dist/ (newer than its sources)');
  else await build({ root: ROOT, logLevel: 'warn' });
}

/** Builds if needed, serves the site, opens Chromium, runs `fn(baseUrl, browser)`, and tears it all down. */
export async function withSite<T>(fn: (baseUrl: string, browser: Browser) => Promise<T>): Promise<T> {
  await ensureBuilt();
  const server = await preview({
    root: ROOT,
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    logLevel: 'warn',
  });
  const url = server.resolvedUrls?.local[0];
  const browser = await launch();
  try {
    if (!url) throw new Error('vite preview did not report a URL');
    return await fn(url, browser);
  } finally {
    await browser.close();
    await server.close();
  }
}
