/**
 * For the browser and soak projects: builds the site once into a fresh temporary folder (never the
 * working tree, so a concurrent `vite build` of dist/ cannot serve a half-built page to the tests),
 * serves it with `vite preview` on a free loopback port, and starts the one headless Chromium that
 * every test file connects to (tests/support/browser.ts).
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { TestProject } from 'vitest/node';
import { build, preview } from 'vite';
import { launchServer } from './browser.ts';

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
    /** The folder of the built site that baseUrl serves (a test opens it from disk too). */
    siteDir: string;
    chromiumEndpoint: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  const { server: chromium, found } = await launchServer();
  console.log(`browser tests: ${found.path} (${found.source}); CHROMIUM=/path/to/chrome picks another`);
  const outDir = mkdtempSync(join(tmpdir(), 'renh-site-'));
  try {
    await build({
      logLevel: 'warn',
      build: { outDir, emptyOutDir: true, rolldownOptions: { checks: { pluginTimings: false } } },
    });
  } catch (e) {
    await chromium.close();
    rmSync(outDir, { recursive: true, force: true });
    throw e;
  }
  const server = await preview({
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    logLevel: 'warn',
  });
  const url = server.resolvedUrls?.local[0];
  if (!url) throw new Error('vite preview did not report a URL');
  project.provide('baseUrl', url);
  project.provide('siteDir', outDir);
  project.provide('chromiumEndpoint', chromium.wsEndpoint());
  return async () => {
    await server.close();
    await chromium.close();
    rmSync(outDir, { recursive: true, force: true });
  };
}
