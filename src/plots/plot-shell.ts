/** The shell of a 2-D Plotly figure (its <figure>, graphs, status line and caption) and a one-graph figure's redraw loop. */
import type { Layout, PlotlyStatic, Trace } from 'plotly.js/lib/core';
import type { FigureView } from '../figures/contract.ts';
import { errorMessage } from '../ui/format.ts';
import { figureShell, updatingMark, type FigureShell } from '../ui/figure-shell.ts';
import { sliderHeld } from '../ui/held.ts';
import { showMessage } from '../ui/message.ts';
import { createRedrawRunner, type Pacing } from './redraw-runner.ts';
import { compactLayout, compactTraces, COMPACT_BELOW } from './plot-layout.ts';
import { loadPlotly, plotConfig, purgePlot } from './plotly.ts';
import './plots.css';
import './beyond.css';

/** The pacing of an expensive figure's redraws during a drag: after the control settles, marked meanwhile. */
export function settlePacing(mark: (on: boolean) => void): Pacing {
  // Figure 5's WebGL surface, the distance sweep and the best-factor curves each cost one long frame or
  // more, so during a drag (from its first input, when a slider is held) they wait until the control
  // settles (no input for 150 ms) and are marked as updating meanwhile (updatingMark). The cheap views
  // (the spheres, the readouts, the small 2-D plots) follow the drag live.
  return { quietMs: 150, maxWaitMs: Infinity, onWaiting: mark, held: sliderHeld };
}

/** A plot figure's elements: the graph divs, a status line for slow work, and the caption. */
export interface PlotShell extends FigureShell {
  graphs: HTMLElement[];
}

/** A figure shell with a graph div per class of `graphs`, appended to `root`. */
export function plotShell(root: HTMLElement, className: string, graphs: readonly string[] = ['']): PlotShell {
  // The graphs take their size from CSS (plots.css, beyond.css), as every plot here does.
  const gds = graphs.map((cls) => {
    const gd = document.createElement('div');
    gd.className = `plot-graph ${cls}`.trim();
    return gd;
  });
  return { ...figureShell(root, `plot-figure ${className}`, gds, 'plot-readout'), graphs: gds };
}

/** Plotly.react of `traces` and `layout` into `gd`, in their compact form when `gd` is small (compactLayout). */
export function reactFitted(
  P: PlotlyStatic,
  gd: HTMLElement,
  traces: Trace[],
  layout: Layout,
): Promise<unknown> {
  const w = gd.clientWidth,
    h = gd.clientHeight;
  return P.react(gd, compactTraces(traces, w, h), compactLayout(layout, w, h), plotConfig());
}

/** Whether graph `gd` is small enough for the compact layout (compactLayout). */
export function isCompact(gd: HTMLElement): boolean {
  const w = gd.clientWidth,
    h = gd.clientHeight;
  return w > 0 && h > 0 && (w < COMPACT_BELOW.width || h < COMPACT_BELOW.height);
}

/** Draws `figure()` in the shell's one graph, and again on every update (live, or settled if `settle`). */
export async function runPlotFigure(
  shell: PlotShell,
  figure: () => Promise<{ traces: Trace[]; layout: Layout }> | { traces: Trace[]; layout: Layout },
  settle = false,
): Promise<FigureView> {
  // Live: one draw at a time, of the newest state; an expensive figure (`settle`) redraws once a dragged
  // control settles (settlePacing).
  const gd = shell.graphs[0] as HTMLElement;
  let Plotly: PlotlyStatic | null = null,
    revision = 0,
    compact = false;
  const draw = async () => {
    Plotly ??= await loadPlotly();
    // `figure` writes the status text first: embedded, the graph takes the height the text leaves when
    // Plotly measures it.
    const { traces, layout } = await figure();
    compact = isCompact(gd);
    await reactFitted(Plotly, gd, traces, layout);
    shell.figure.dataset.revision = String(++revision);
  };
  const runner = createRedrawRunner(
    draw,
    (err) => {
      if (Plotly) purgePlot(Plotly, gd);
      shell.status.textContent = '';
      showMessage(gd, `This figure could not be drawn: ${errorMessage(err)}`);
      runner.dispose();
    },
    settle ? settlePacing(updatingMark(shell.figure)) : undefined,
  );
  // A graph resized across COMPACT_BELOW (a frame resized, a phone turned) is laid out again.
  const sizes = new ResizeObserver(() => {
    if (isCompact(gd) !== compact) runner.request();
  });
  sizes.observe(gd);
  runner.request();
  await runner.idle();
  return {
    update() {
      runner.request();
    },
    idle: () => runner.idle(),
    dispose() {
      sizes.disconnect();
      runner.dispose();
      if (Plotly) purgePlot(Plotly, gd);
      shell.figure.remove();
    },
  };
}
