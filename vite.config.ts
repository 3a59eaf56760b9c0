import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { articleHtml } from './build/article-html.ts';
import { contentSecurityPolicy } from './build/csp.ts';
import { plotlySource } from './build/plotly-source.ts';

export default defineConfig({
  base: './',
  plugins: [articleHtml(), plotlySource(), contentSecurityPolicy()],
  build: {
    target: 'es2022',
    // Fonts stay files (a data: font would need font-src data: in the policy, build/csp.ts); the rest as Vite decides.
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
});
