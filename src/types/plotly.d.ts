/**
 * The part of plotly.js that src/plots uses, for the modules of its custom bundle (plotly-bundle.ts; the
 * CommonJS modules under plotly.js/lib have no types of their own). Traces and layouts are plain objects
 * checked by Plotly itself; the graph div gains `data`, `layout` and event methods.
 */
declare module 'plotly.js/lib/core' {
  /** One point of a plotly_hover / plotly_click event. */
  export interface PlotlyPoint {
    x?: unknown;
    y?: unknown;
    z?: unknown;
    curveNumber?: number;
    pointNumber?: unknown;
  }

  /** The data of a plotly_hover / plotly_click event. */
  export interface PlotlyEvent {
    points?: PlotlyPoint[];
  }

  /** A div that Plotly has drawn into. */
  export interface PlotlyGraphDiv extends HTMLElement {
    data?: Record<string, unknown>[];
    layout?: Record<string, unknown>;
    on(event: 'plotly_hover' | 'plotly_click', handler: (e: PlotlyEvent) => void): void;
    on(event: 'plotly_unhover' | 'plotly_afterplot', handler: () => void): void;
    removeAllListeners?(event?: string): void;
  }

  export type Trace = Record<string, unknown>;
  export type Layout = Record<string, unknown>;
  export type Config = Record<string, unknown>;

  /** The Plotly namespace (the bundle's default export). */
  export interface PlotlyStatic {
    react(gd: HTMLElement, data: Trace[], layout?: Layout, config?: Config): Promise<PlotlyGraphDiv>;
    purge(gd: HTMLElement): void;
    /** Adds trace modules (plotly.js/lib/<trace>) to the core. */
    register(modules: readonly unknown[]): void;
  }

  const Plotly: PlotlyStatic;
  export default Plotly;
}

/** A trace module of plotly.js, registered into the core by plotly-bundle.ts. */
declare module 'plotly.js/lib/*' {
  const traceModule: unknown;
  export default traceModule;
}
