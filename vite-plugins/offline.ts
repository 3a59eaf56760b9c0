/**
 * The offline edition (`npm run build:offline`, Vite's mode "offline"): the article as one HTML file,
 * dist-offline/index.html, that works opened from disk (file://), where browsers refuse module scripts
 * loaded from files. The build puts everything in one script (dynamic imports inlined, Plotly included),
 * every asset as a data: URL (KaTeX's fonts: their woff2 only, which every browser that runs modules
 * reads), the stylesheet in a <style>, and the Web Worker as a blob: URL made from its inlined code. The
 * file gets a policy of its own (the site's, vite-plugins/csp.ts, allows no inline script): its one
 * script by hash, workers from blob:, fonts and images from data:, nothing from anywhere else.
 *
 * A small plugin rather than vite-plugin-singlefile: that one inlines no Web Worker, writes no policy,
 * and peers on Rollup, which Vite 8 no longer brings.
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Plugin, Rolldown } from 'vite';

/** The Vite mode of the offline build. */
export const OFFLINE_MODE = 'offline';

/** Where the offline build writes, unless told otherwise. */
export const OFFLINE_DIR = 'dist-offline';

const ROOT = join(import.meta.dirname, '..');

/** The offline file's policy, with the hash of its one inline script. */
export function offlinePolicy(scriptHash: string): string {
  return [
    "default-src 'none'",
    `script-src '${scriptHash}'`,
    'worker-src blob:',
    "style-src 'unsafe-inline'",
    'img-src data: blob:',
    'font-src data:',
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/** The CSP source of an inline script's text: 'sha256-…'. */
export function scriptHash(text: string): string {
  return `sha256-${createHash('sha256').update(text, 'utf8').digest('base64')}`;
}

/**
 * `code` made safe inside an inline <script>: `</script` (which would end it) becomes `<\/script`, the
 * same text in a string, template or regular expression. An HTML comment opener cannot be escaped that
 * way, so it fails the build.
 */
export function inlineScriptText(code: string): string {
  if (code.includes('<!--'))
    throw new Error('offline build: the bundle contains "<!--", which an inline script cannot hold');
  return code.replace(/<\/(script)/gi, '<\\/$1');
}

/** KaTeX's font fallbacks after its woff2 (woff and TrueType), which the offline file leaves out. */
const FONT_FALLBACK = /,\s*url\([^)]*\.(?:woff|ttf)\)\s*format\(["']?(?:woff|truetype)["']?\)/g;

/** The expression of a blob: URL holding `code` as a script. */
const blobUrl = (code: string) =>
  `URL.createObjectURL(new Blob([${JSON.stringify(code)}],{type:"text/javascript"}))`;

/** Escapes `s` for a RegExp. */
const literal = (s: string) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

/** Replaces, in `code`, each `new URL("…/NAME", import.meta.url)` of a worker file by a blob: URL of its code. */
function inlineWorkers(code: string, workers: ReadonlyMap<string, string>): string {
  let out = code;
  for (const [fileName, source] of workers) {
    const base = literal(fileName.split('/').pop() ?? fileName);
    const ref = new RegExp(
      `new URL\\(\\s*([\`'"])(?:\\./)?(?:[\\w-]+/)*${base}\\1\\s*,\\s*import\\.meta\\.url\\s*\\)`,
      'g',
    );
    out = out.replace(ref, () => `new URL(${blobUrl(source)})`);
    if (out.includes(base))
      throw new Error(`offline build: a reference to the worker ${fileName} was not inlined`);
  }
  return out;
}

/** The page icon (public/favicon.svg) as a data: URL. */
function iconDataUrl(): string {
  const svg = readFileSync(join(ROOT, 'public', 'favicon.svg'));
  return `data:image/svg+xml;base64,${svg.toString('base64')}`;
}

/** Puts the bundle's one script, its stylesheets and its icon into `html`, and its policy first in the head. */
function assemble(html: string, script: string, styles: readonly string[]): string {
  const text = inlineScriptText(script);
  const policy = `<meta http-equiv="Content-Security-Policy" content="${offlinePolicy(scriptHash(text))}" />`;
  return html
    .replace(/<script type="module"[^>]*\bsrc="[^"]*"[^>]*><\/script>\s*/, '')
    .replace(/<link rel="stylesheet"[^>]*>\s*/g, '')
    .replace(/<script[^>]*\ssrc="[^"]*file-note\.js"[^>]*><\/script>\s*/, '')
    .replace(/(<link rel="icon" href=")[^"]*(")/, `$1${iconDataUrl()}$2`)
    .replace('<head>', () => `<head>\n    ${policy}`)
    .replace('</head>', () => `${styles.map((css) => `<style>${css}</style>`).join('')}\n  </head>`)
    .replace('</body>', () => `<script type="module">${text}</script>\n  </body>`);
}

/** One file's worth of the bundle, checked: one entry chunk and nothing else that would be a file. */
function collect(bundle: Rolldown.OutputBundle) {
  const chunks = Object.values(bundle).filter((f): f is Rolldown.OutputChunk => f.type === 'chunk');
  const assets = Object.values(bundle).filter((f): f is Rolldown.OutputAsset => f.type === 'asset');
  const html = assets.find((a) => a.fileName === 'index.html');
  const [entry, ...more] = chunks;
  if (!html || !entry || more.length > 0)
    throw new Error(
      `offline build: expected index.html and one script, got ${Object.keys(bundle).join(', ')}`,
    );
  const styles = assets.filter((a) => a.fileName.endsWith('.css'));
  const workers = new Map(
    assets.filter((a) => /worker[^/]*\.js$/.test(a.fileName)).map((a) => [a.fileName, String(a.source)]),
  );
  const others = assets.filter((a) => a !== html && !styles.includes(a) && !workers.has(a.fileName));
  if (others.length > 0)
    throw new Error(
      `offline build: files left outside index.html: ${others.map((a) => a.fileName).join(', ')}`,
    );
  return { html, entry, styles, workers };
}

/** The offline edition's plugin: the build settings of the file's header, then the file assembled. */
export function offlineEdition(): Plugin {
  return {
    name: 'renh-offline-edition',
    enforce: 'post',
    apply: (_config, env) => env.mode === OFFLINE_MODE && env.command === 'build',
    config(config) {
      config.publicDir = false;
      config.worker = { format: 'es', rolldownOptions: { output: { codeSplitting: false } } };
      const build = (config.build ??= {});
      build.outDir ??= OFFLINE_DIR;
      build.assetsInlineLimit = () => true;
      build.cssCodeSplit = false;
      build.modulePreload = false;
      build.chunkSizeWarningLimit = 4000;
      // One entry, the article, and its dynamic imports in the one script (the config may name either key).
      const input = join(ROOT, 'index.html');
      const given = [build.rollupOptions, build.rolldownOptions].filter((o) => o !== undefined);
      if (given.length === 0) given.push((build.rolldownOptions = {}));
      for (const o of given) {
        o.input = input;
        o.output = { ...(Array.isArray(o.output) ? {} : o.output), codeSplitting: false };
      }
    },
    transform: {
      order: 'pre',
      handler: (code, id) => (/[\\/]katex[\\/].*\.css$/.test(id) ? code.replace(FONT_FALLBACK, '') : null),
    },
    generateBundle: {
      order: 'post',
      handler(_options, bundle) {
        const { html, entry, styles, workers } = collect(bundle);
        const script = inlineWorkers(entry.code, workers);
        html.source = assemble(
          String(html.source),
          script,
          styles.map((s) => String(s.source)),
        );
        for (const name of Object.keys(bundle)) if (name !== 'index.html') delete bundle[name];
      },
    },
  };
}
