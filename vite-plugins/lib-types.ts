/**
 * A Vite plugin for the package build: each entry's declarations bundled into one file (by
 * dts-bundle-generator, over tsconfig.lib.json), written beside the built modules as NAME.d.ts for the ES
 * module and NAME.d.cts for the CommonJS one. A bundled declaration file imports nothing, so the same text
 * is honest for both formats; the two extensions tell TypeScript which format each describes.
 */
import { writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { generateDtsBundle } from 'dts-bundle-generator';
import type { Plugin } from 'vite';

const ROOT = resolve(import.meta.dirname, '..');

/** The plugin, for entries `{ name: source path }` (the build's lib entries). */
export function libTypes(entries: Record<string, string>): Plugin {
  return {
    name: 'lib-types',
    apply: 'build',
    writeBundle(options) {
      if (options.format !== 'es' || !options.dir) return;
      const names = Object.keys(entries);
      const texts = generateDtsBundle(
        names.map((name) => ({
          filePath: entries[name] as string,
          output: { noBanner: true, exportReferencedTypes: false },
        })),
        { preferredConfigPath: join(ROOT, 'tsconfig.lib.json') },
      );
      names.forEach((name, i) => {
        for (const ext of ['d.ts', 'd.cts'])
          writeFileSync(join(options.dir as string, `${name}.${ext}`), texts[i] as string);
      });
    },
  };
}
