import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { libTypes } from './vite-plugins/lib-types.ts';

const entries = {
  index: resolve(import.meta.dirname, 'src/math/index.ts'),
  glsl: resolve(import.meta.dirname, 'src/glsl/index.ts'),
};

/**
 * The package's build (`npm run build:lib`, run by `prepack`) into dist-lib/: the math module (index) and
 * the GLSL entry (glsl), each as one self-contained ES module (.js, which a browser can load from a static
 * path) and one CommonJS module (.cjs), with no dependencies, and their bundled types (.d.ts, .d.cts).
 */
export default defineConfig({
  publicDir: false,
  logLevel: 'warn',
  plugins: [libTypes(entries)],
  build: {
    outDir: 'dist-lib',
    emptyOutDir: true,
    target: 'es2022',
    minify: false,
    // Readable modules without their JSDoc (the .d.ts files carry it). The types take seconds (a
    // TypeScript program): expected, not a slow plugin to report.
    rolldownOptions: { checks: { bundlerTimings: false }, output: { comments: { jsdoc: false } } },
    lib: {
      entry: entries,
      formats: ['es', 'cjs'],
      fileName: (format, name) => `${name}.${format === 'es' ? 'js' : 'cjs'}`,
    },
  },
});
