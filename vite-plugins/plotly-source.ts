/**
 * What plotly.js's CommonJS source needs to be bundled by Vite (src/plots/plotly-bundle.ts): its
 * modules read Node's `global`, and its registry requires maplibre-gl's stylesheet for map traces, which
 * this site does not register, so the stylesheet is replaced by an empty module.
 */
import type { Plugin } from 'vite';

const MAPLIBRE_CSS = 'maplibre-gl/dist/maplibre-gl.css';
const EMPTY = '\0plotly-no-map-css';

/** The plugin: `global` defined as the browser's globalThis, and maplibre-gl's stylesheet dropped. */
export function plotlySource(): Plugin {
  return {
    name: 'plotly-source',
    enforce: 'pre',
    config: () => ({ define: { global: 'globalThis' } }),
    resolveId: (id) => (id === MAPLIBRE_CSS ? EMPTY : null),
    load: (id) => (id === EMPTY ? '' : null),
  };
}
