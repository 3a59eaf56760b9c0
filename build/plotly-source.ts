/**
 * What plotly.js's CommonJS source needs to be bundled by Vite (src/plots/plotly-bundle.ts): its
 * modules read Node's `global`, and its registry requires maplibre-gl's stylesheet for map traces, which
 * this site does not register, so the stylesheet is replaced by an empty module.
 */
import type { Plugin, UserConfig } from 'vite';

const MAPLIBRE_CSS = 'maplibre-gl/dist/maplibre-gl.css';
const EMPTY = '\0plotly-no-map-css';

/** The plugin dropping maplibre-gl's stylesheet from the build. */
export function plotlySource(): Plugin {
  return {
    name: 'plotly-source',
    enforce: 'pre',
    resolveId: (id) => (id === MAPLIBRE_CSS ? EMPTY : null),
    load: (id) => (id === EMPTY ? '' : null),
  };
}

/** `global` as the browser's globalThis, for plotly.js's modules. */
export const plotlyDefine: UserConfig['define'] = { global: 'globalThis' };
