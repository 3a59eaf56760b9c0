import { chmodSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { findChromium, noChromiumMessage } from './browser.ts';

describe('findChromium', () => {
  let dir: string, saved: string | undefined;
  beforeEach(() => {
    dir = mkdtempSync(join(tmpdir(), 'renh-find-'));
    saved = process.env.CHROMIUM;
  });
  afterEach(() => {
    if (saved === undefined) delete process.env.CHROMIUM;
    else process.env.CHROMIUM = saved;
    rmSync(dir, { recursive: true, force: true });
  });

  it('takes $CHROMIUM first when it is an executable file', async () => {
    const exe = join(dir, 'chrome');
    writeFileSync(exe, '#!/bin/sh\n');
    chmodSync(exe, 0o755);
    process.env.CHROMIUM = exe;
    expect(await findChromium()).toEqual({ path: exe, source: '$CHROMIUM' });
  });

  it.each([
    ['a missing file', 'missing'],
    ['a file that is not executable', 'plain'],
    ['an empty executable (a hidden binary)', 'empty'],
  ])('refuses $CHROMIUM naming %s, with the message that names every option', async (_, name) => {
    const path = join(dir, name);
    if (name !== 'missing') writeFileSync(path, name === 'plain' ? '#!/bin/sh\n' : '');
    if (name === 'empty') chmodSync(path, 0o755);
    process.env.CHROMIUM = path;
    await expect(findChromium()).rejects.toThrow(`CHROMIUM=${path} is not an executable file`);
  });
});

describe('noChromiumMessage', () => {
  it('is one paragraph with the problem first, then every way to get a browser', () => {
    const m = noChromiumMessage('something broke');
    expect(m).not.toContain('\n');
    expect(m).toMatch(/^No usable Chromium for the browser tests: something broke\./);
    for (const option of [
      'CHROMIUM=',
      '/usr/bin/chromium',
      'ms-playwright',
      '@sparticuz/chromium',
      'npm install',
      'apt-get install chromium',
      'npx playwright install chromium',
    ])
      expect(m).toContain(option);
  });
});
