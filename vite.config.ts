import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { articleHtml } from './vite-plugins/article-html.ts';
import { contentSecurityPolicy } from './vite-plugins/csp.ts';
import { OFFLINE_MODE, offlineEdition } from './vite-plugins/offline.ts';
import { plotlySource } from './vite-plugins/plotly-source.ts';
import { renhFigureEntry } from './vite-plugins/renh-figure-entry.ts';

/** Whether `npm run dev` has a desktop to open a browser on; without one it only prints the URL. */
const desktop =
  process.platform === 'darwin' ||
  process.platform === 'win32' ||
  Boolean(process.env.DISPLAY || process.env.WAYLAND_DISPLAY);

// `--mode offline` (npm run build:offline) builds the one-file edition, which carries a policy of its own.
export default defineConfig(({ mode }) => ({
  base: './',
  server: { open: desktop },
  plugins: [
    articleHtml(),
    plotlySource(),
    // The offline file is the article alone: no embed page beside it, so no <renh-figure> script either.
    ...(mode === OFFLINE_MODE ? [offlineEdition()] : [contentSecurityPolicy(), renhFigureEntry()]),
  ],
  build: {
    target: 'es2022',
    // Fonts stay files (a data: font would need font-src data: in the policy, vite-plugins/csp.ts); the rest as Vite decides.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf|otf|eot)$/i.test(file) ? false : undefined),
    // Plotly's lazy chunks (src/plots/plotly-bundle.ts and the surface trace) are up to 0.65 MB each.
    chunkSizeWarningLimit: 700,
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'embed.html'),
      },
    },
  },
}));
