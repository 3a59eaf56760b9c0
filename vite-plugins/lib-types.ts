/**
 * A Vite plugin for the package build: each entry's declarations bundled into one file (by
 * dts-bundle-generator, over tsconfig.lib.json), written beside the built modules as NAME.d.cts for the
 * CommonJS module, and NAME.d.ts for the ES module as one line re-exporting it (an ES module may import a
 * CommonJS one, and both modules export the same names; the tarball carries the declarations once).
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
        writeFileSync(join(options.dir as string, `${name}.d.cts`), texts[i] as string);
        writeFileSync(join(options.dir as string, `${name}.d.ts`), `export * from './${name}.cjs';\n`);
      });
    },
  };
}
