import { defineConfig } from 'vitest/config';

/** The browser projects' shared settings: one built site and one Chromium for the whole run. */
const browserProject = {
  globalSetup: ['tests/support/global-setup.ts'],
  testTimeout: 120_000,
  hookTimeout: 120_000,
  fileParallelism: false,
};

export default defineConfig({
  test: {
    reporters: ['default', './tests/support/slowest-files.ts'],
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/**/*.browser.test.ts', 'tests/**/*.soak.test.ts', '**/node_modules/**'],
          setupFiles: ['tests/support/fast-check-seed.ts'],
        },
      },
      { test: { name: 'browser', include: ['tests/**/*.browser.test.ts'], ...browserProject } },
      { test: { name: 'soak', include: ['tests/**/*.soak.test.ts'], ...browserProject } },
    ],
  },
});
