import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { articleHtml } from './build/article-html.ts';
import { plotlyDefine, plotlySource } from './build/plotly-source.ts';

export default defineConfig({
  base: './',
  plugins: [articleHtml(), plotlySource()],
  define: plotlyDefine,
  build: {
    target: 'es2022',
    // The Plotly bundle (src/plots/plotly-bundle.ts, 1.7 MB, 0.56 MB gzip) is one lazy chunk by design.
    chunkSizeWarningLimit: 1800,
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'embed.html'),
      },
    },
  },
});
