/**
 * Emits renh-figure.js (src/embed/renh-figure.ts) beside the site's pages after the site's build: one
 * self-contained ES module under a fixed name, which a docs page loads alone. It reads the frames
 * (src/figures/frames.ts) and the parameter table's keys, no figure module.
 */
import { resolve } from 'node:path';
import { build, type Plugin, type ResolvedConfig } from 'vite';

const ENTRY = resolve(import.meta.dirname, '../src/embed/renh-figure.ts');

/** The plugin: after the site's bundle is written, builds the element into the same folder. */
export function renhFigureEntry(): Plugin {
  let config: ResolvedConfig;
  return {
    name: 'renh-figure-entry',
    apply: 'build',
    configResolved(c) {
      config = c;
    },
    async closeBundle() {
      await build({
        configFile: false,
        root: config.root,
        publicDir: false,
        logLevel: 'warn',
        build: {
          outDir: resolve(config.root, config.build.outDir),
          emptyOutDir: false,
          copyPublicDir: false,
          target: 'es2022',
          minify: true,
          lib: { entry: ENTRY, formats: ['es'], fileName: () => 'renh-figure.js' },
          rolldownOptions: { output: { minify: true } },
        },
      });
    },
  };
}
