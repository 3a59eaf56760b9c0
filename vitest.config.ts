import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

/** The browser projects' shared settings: one built site and one Chromium for the whole run. */
const browserProject = {
  globalSetup: ['tests/support/global-setup.ts'],
  testTimeout: 120_000,
  hookTimeout: 120_000,
  // A poll waits for a redraw, a worker's result or the URL to follow a change: on two shared cores with
  // two browser files running, that can take seconds (Vitest's default gives up after one). The polls
  // assert the value reached, not how soon: speed is the benchmarks' to measure.
  expect: { poll: { timeout: 15_000 } },
};

export default defineConfig({
  test: {
    // Vitest's default (one worker fewer than cores) is one worker on a 2-core machine, which runs every
    // file in turn; the browser files spend much of their time waiting on Chromium, so run two at a time.
    maxWorkers: Math.max(2, availableParallelism() - 1),
    reporters: ['default', './tests/support/slowest-files.ts'],
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: [
            'tests/**/*.browser.test.ts',
            'tests/**/*.smoke.test.ts',
            'tests/**/*.soak.test.ts',
            '**/node_modules/**',
          ],
          setupFiles: ['tests/support/fast-check-seed.ts'],
          // Some files build or type-check a consumer (seconds alone, far longer on a loaded machine).
          testTimeout: 60_000,
        },
      },
      // The browser smoke test `npm test` runs; every other browser test is `npm run test:browser`'s.
      { test: { name: 'smoke', include: ['tests/**/*.smoke.test.ts'], ...browserProject } },
      { test: { name: 'browser', include: ['tests/**/*.browser.test.ts'], ...browserProject } },
      {
        // One soak file at a time, each given minutes: they measure memory over hundreds of changes.
        test: {
          name: 'soak',
          include: ['tests/**/*.soak.test.ts'],
          ...browserProject,
          testTimeout: 600_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
