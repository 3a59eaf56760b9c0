/**
 * Headless Chromium for the browser tests and benchmarks, driven by playwright-core (which downloads
 * nothing). findChromium() looks, in order, at $CHROMIUM, a system Chromium or Chrome, a
 * Playwright-managed browser, and last the @sparticuz/chromium devDependency (a Chromium build inside an
 * npm package, unpacked into node_modules/.cache on first use). WebGL 2 runs on SwiftShader.
 */
import {
  accessSync,
  constants,
  existsSync,
  mkdirSync,
  mkdtempSync,
  readdirSync,
  renameSync,
  rmSync,
  statSync,
} from 'node:fs';
import { homedir, tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type BrowserContext, type Page } from 'playwright-core';
import { afterAll, beforeAll, inject } from 'vitest';

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];

/** The window size every test page starts with. */
export const VIEWPORT = { width: 1200, height: 900 };

/** The usual places of a system Chromium or Chrome (Linux distributions, snap, macOS). */
const SYSTEM_CHROMIUMS = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/snap/bin/chromium',
  '/Applications/Chromium.app/Contents/MacOS/Chromium',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
];

/** A Chromium executable and where it was found (for messages). */
export interface FoundChromium {
  path: string;
  source: string;
}

const ROOT = join(import.meta.dirname, '..', '..');

/** True when `path` is a non-empty file this process may execute. */
function isExecutable(path: string): boolean {
  try {
    accessSync(path, constants.X_OK);
    const s = statSync(path);
    return s.isFile() && s.size > 0;
  } catch {
    return false;
  }
}

/** Chromium executables that `npx playwright install chromium` left, newest build first. */
function playwrightChromiums(): string[] {
  const dir =
    process.env.PLAYWRIGHT_BROWSERS_PATH ??
    join(homedir(), process.platform === 'darwin' ? 'Library/Caches/ms-playwright' : '.cache/ms-playwright');
  if (!existsSync(dir)) return [];
  const builds = readdirSync(dir)
    .filter((n) => /^chromium(_headless_shell)?-\d+$/.test(n))
    .sort((a, b) => Number(b.split('-')[1]) - Number(a.split('-')[1]));
  const inside = [
    'chrome-linux64/chrome',
    'chrome-linux/chrome',
    'chrome-headless-shell-linux64/chrome-headless-shell',
    'chrome-linux/headless_shell',
  ];
  return builds.flatMap((b) => inside.map((p) => join(dir, b, p)));
}

/**
 * @sparticuz/chromium's binary, unpacked (once, atomically) into node_modules/.cache rather than its
 * default /tmp, so that another project's /tmp/chromium of another version is never picked up.
 */
async function sparticuzChromium(): Promise<string> {
  const { default: pack } = await import('@sparticuz/chromium');
  const cache = join(ROOT, 'node_modules', '.cache', 'sparticuz-chromium');
  const binary = join(cache, 'chromium');
  if (isExecutable(binary)) return binary;
  mkdirSync(join(ROOT, 'node_modules', '.cache'), { recursive: true });
  const staging = mkdtempSync(`${cache}-unpacking-`);
  const tmp = process.env.TMPDIR;
  process.env.TMPDIR = staging; // @sparticuz/chromium unpacks into os.tmpdir()
  try {
    await pack.executablePath();
  } finally {
    if (tmp === undefined) delete process.env.TMPDIR;
    else process.env.TMPDIR = tmp;
  }
  try {
    renameSync(staging, cache);
  } catch {
    rmSync(staging, { recursive: true, force: true }); // another process won the race
  }
  if (!isExecutable(binary)) throw new Error(`unpacking gave no executable at ${binary}`);
  return binary;
}

/** One paragraph naming every way to give the tests a Chromium, after what went wrong. */
export function noChromiumMessage(problem: string): string {
  return (
    `No usable Chromium for the browser tests: ${problem}. They look, in order, at $CHROMIUM, ` +
    `a system Chromium or Chrome (${SYSTEM_CHROMIUMS.slice(0, 4).join(', ')}), a Playwright-managed ` +
    `Chromium under ~/.cache/ms-playwright, and the @sparticuz/chromium devDependency that \`npm install\` ` +
    `brings from the npm registry (unpacked into node_modules/.cache on first use; it needs the NSS ` +
    `libraries, Debian's libnss3). To fix it: run \`npm install\` again if node_modules is incomplete; or ` +
    `point CHROMIUM at any Chromium or Chrome executable (CHROMIUM=/path/to/chrome npm test); or install ` +
    `one, e.g. \`apt-get install chromium\` on Debian (as root) or \`npx playwright install chromium\` ` +
    `where its download is reachable.`
  );
}

/** The Chromium the tests use: $CHROMIUM, else a system one, a Playwright one, or @sparticuz/chromium. */
export async function findChromium(): Promise<FoundChromium> {
  const env = process.env.CHROMIUM;
  if (env) {
    if (!isExecutable(env)) throw new Error(noChromiumMessage(`CHROMIUM=${env} is not an executable file`));
    return { path: env, source: '$CHROMIUM' };
  }
  for (const path of [...SYSTEM_CHROMIUMS, ...playwrightChromiums()]) {
    if (isExecutable(path)) return { path, source: path.includes('ms-playwright') ? 'Playwright' : 'system' };
  }
  try {
    return { path: await sparticuzChromium(), source: '@sparticuz/chromium' };
  } catch (e) {
    const why = e instanceof Error ? e.message.split('\n')[0] : String(e);
    throw new Error(
      noChromiumMessage(
        `no $CHROMIUM, no system or Playwright Chromium, and @sparticuz/chromium failed (${why})`,
      ),
      { cause: e },
    );
  }
}

/** Runs `start` with the Chromium found, turning a launch failure into the one-paragraph message. */
async function withChromium<T>(start: (path: string, found: FoundChromium) => Promise<T>): Promise<T> {
  const found = await findChromium();
  try {
    return await start(found.path, found);
  } catch (e) {
    // Playwright's first line, and what the browser itself wrote on stderr (e.g. a missing library).
    // eslint-disable-next-line no-control-regex -- Playwright colours its message
    const lines = (e instanceof Error ? e.message : String(e)).replace(/\x1b\[\d+m/g, '').split('\n');
    const stderr = lines.filter((l) => l.includes('[err]')).map((l) => l.replace(/^.*\[err\]\s*/, ''));
    const why = [...new Set([lines[0], ...stderr])].slice(0, 3).join('; ');
    throw new Error(noChromiumMessage(`${found.path} (${found.source}) did not start: ${why}`), {
      cause: e,
    });
  }
}

/** Starts one headless Chromium that test files connect to (see connect); returns it and where it came from. */
export async function launchServer() {
  let found: FoundChromium | undefined;
  const server = await withChromium((executablePath, from) => {
    found = from;
    return chromium.launchServer({ executablePath, headless: true, args: CHROMIUM_ARGS });
  });
  return { server, found: found as FoundChromium };
}

/** A browser session: its context, and a function that closes it (and removes what it left). */
export interface Browser {
  context: BrowserContext;
  close(): Promise<void>;
}

/** Launches headless Chromium of its own with a fresh profile; `extraArgs` adds flags (e.g. --disable-webgl). */
export async function launch(extraArgs: string[] = []): Promise<Browser> {
  const dir = mkdtempSync(join(tmpdir(), 'renh-chromium-'));
  const context = await withChromium((executablePath) =>
    chromium.launchPersistentContext(dir, {
      executablePath,
      headless: true,
      args: [...CHROMIUM_ARGS, ...extraArgs],
      viewport: VIEWPORT,
    }),
  );
  return {
    context,
    async close() {
      await context.close();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

/** A fresh context in the run's shared Chromium (started by tests/support/global-setup.ts). */
export async function connect(): Promise<Browser> {
  const browser = await chromium.connect(inject('chromiumEndpoint'));
  const context = await browser.newContext({ viewport: VIEWPORT });
  return {
    context,
    async close() {
      await context.close();
      await browser.close(); // for a connected browser: disconnects, the server keeps running
    },
  };
}

/**
 * A browser for the tests of the file (or describe block), from beforeAll to afterAll: a context in
 * the shared Chromium, or, with `extraArgs` (e.g. --disable-webgl), a Chromium of its own.
 */
export function useBrowser(extraArgs: string[] = []): () => Browser {
  let browser: Browser | undefined;
  beforeAll(async () => {
    browser = extraArgs.length > 0 ? await launch(extraArgs) : await connect();
  });
  afterAll(async () => {
    await browser?.close();
  });
  return () => {
    if (!browser) throw new Error('the browser is launched in beforeAll: use it in a test or a later hook');
    return browser;
  };
}

/** Console errors and uncaught exceptions of a page, collected from the moment it is opened. */
export function collectErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  return errors;
}

/** Opens `embed.html?{query}` and waits until its figure root has data-ready="true". */
export async function openFigure(page: Page, baseUrl: string, query: string): Promise<void> {
  await page.goto(new URL(`embed.html?${query}`, baseUrl).href);
  await page.waitForSelector('#figure[data-ready="true"]', { timeout: 60_000 });
}
