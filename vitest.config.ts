import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: [
            'tests/unit/**/*.test.ts',
            'tests/scripts/**/*.test.ts',
            'tests/package/**/*.test.ts',
            'tests/glsl/**/*.test.ts',
            'tests/embed/**/*.test.ts',
          ],
          exclude: ['**/node_modules/**', 'tests/**/*.browser.test.ts'],
          setupFiles: ['tests/unit/fast-check-seed.ts'],
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts', 'tests/embed/**/*.browser.test.ts'],
          globalSetup: ['tests/browser/global-setup.ts'],
          testTimeout: 120_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
