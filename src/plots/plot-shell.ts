/** The shell of a 2-D Plotly figure (its <figure>, graphs, status line and caption) and a one-graph figure's redraw loop. */
import type { Layout, PlotlyStatic, Trace } from 'plotly.js/lib/core';
import type { FigureView } from '../figures/contract.ts';
import { errorMessage } from '../ui/format.ts';
import { figureShell, updatingMark, type FigureShell } from '../ui/figure-shell.ts';
import { showMessage } from '../ui/message.ts';
import { createRedrawRunner, type Pacing } from './redraw-runner.ts';
import { loadPlotly, plotConfig, purgePlot } from './plotly.ts';
import './plots.css';
import './beyond.css';

/**
 * How an expensive figure's redraws are paced while a slider is dragged (createRedrawRunner's pacing):
 * Figure 5's WebGL surface, the distance sweep and the best-factor curves each cost one long frame or
 * more, so during a drag they wait until the control settles (no input for 150 ms) and are marked as
 * updating meanwhile (updatingMark). The cheap views (the spheres, the readouts, the small 2-D plots)
 * follow the drag live.
 */
export function settlePacing(mark: (on: boolean) => void): Pacing {
  return { quietMs: 150, maxWaitMs: Infinity, onWaiting: mark };
}

/** A plot figure's elements: the graph divs, a status line for slow work, and the caption. */
export interface PlotShell extends FigureShell {
  graphs: HTMLElement[];
}

/**
 * Builds a figure shell with a graph div per class of `graphs`, appended to `root`. The graphs take their
 * size from CSS (plots.css, beyond.css), as every plot here does.
 */
export function plotShell(root: HTMLElement, className: string, graphs: readonly string[] = ['']): PlotShell {
  const gds = graphs.map((cls) => {
    const gd = document.createElement('div');
    gd.className = `plot-graph ${cls}`.trim();
    return gd;
  });
  return { ...figureShell(root, `plot-figure ${className}`, gds, 'plot-readout'), graphs: gds };
}

/**
 * Draws `figure()` in the shell's one graph, and again on every update: live (one draw at a time, of the
 * newest state), or, for an expensive figure (`settle`), once a dragged control settles (settlePacing).
 */
export async function runPlotFigure(
  shell: PlotShell,
  figure: () => Promise<{ traces: Trace[]; layout: Layout }> | { traces: Trace[]; layout: Layout },
  settle = false,
): Promise<FigureView> {
  const gd = shell.graphs[0] as HTMLElement;
  let Plotly: PlotlyStatic | null = null,
    revision = 0;
  const draw = async () => {
    Plotly ??= await loadPlotly();
    // `figure` writes the status text first: embedded, the graph takes the height the text leaves when
    // Plotly measures it.
    const { traces, layout } = await figure();
    await Plotly.react(gd, traces, layout, plotConfig());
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
  runner.request();
  await runner.idle();
  return {
    update() {
      runner.request();
    },
    dispose() {
      runner.dispose();
      if (Plotly) purgePlot(Plotly, gd);
      shell.figure.remove();
    },
  };
}
