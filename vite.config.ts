import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { articleHtml } from './vite-plugins/article-html.ts';
import { plotlySource } from './vite-plugins/plotly-source.ts';
import { renhFigureEntry } from './vite-plugins/renh-figure-entry.ts';

export default defineConfig({
  base: './',
  plugins: [articleHtml(), plotlySource(), renhFigureEntry()],
  build: {
    target: 'es2022',
    // Plotly's lazy chunks (src/plots/plotly-bundle.ts and the surface trace) are up to 0.65 MB each.
    chunkSizeWarningLimit: 700,
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'embed.html'),
      },
    },
  },
});
