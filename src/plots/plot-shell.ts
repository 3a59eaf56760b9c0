/** The shell of a 2-D Plotly figure (its <figure>, graphs, status line and caption) and a one-graph figure's redraw loop. */
import type { Layout, PlotlyStatic, Trace } from 'plotly.js/lib/core';
import type { FigureView } from '../figures/contract.ts';
import { errorMessage } from '../ui/format.ts';
import { showMessage } from '../ui/message.ts';
import { createRedrawRunner } from './redraw-runner.ts';
import { loadPlotly, plotConfig, purgePlot } from './plotly.ts';
import './plots.css';
import './beyond.css';

/**
 * How the figures' redraws are paced while a slider is dragged (createRedrawRunner's pacing): a Plotly
 * redraw costs 50–200 ms of main thread on these machines, so during a drag they wait for a pause of
 * 120 ms, or redraw every 600 ms, and leave the frames in between to the spheres (as Figure 5 does).
 */
export const DRAG_PACING = { quietMs: 120, maxWaitMs: 600 };

/** A figure's elements: the graph divs, a status line for slow work, and the caption. */
export interface PlotShell {
  figure: HTMLElement;
  graphs: HTMLElement[];
  status: HTMLElement;
  caption: HTMLElement;
}

/**
 * Builds a <figure> with a graph div per class of `graphs`, a polite status line and a caption, appended to
 * `root`. The graphs take their size from CSS (plots.css, beyond.css), as every plot here does.
 */
export function plotShell(root: HTMLElement, className: string, graphs: readonly string[] = ['']): PlotShell {
  const figure = document.createElement('figure');
  figure.className = `plot-figure ${className}`;
  const gds = graphs.map((cls) => {
    const gd = document.createElement('div');
    gd.className = `plot-graph ${cls}`.trim();
    return gd;
  });
  const status = document.createElement('p');
  status.className = 'plot-readout';
  status.setAttribute('aria-live', 'polite');
  const caption = document.createElement('figcaption');
  figure.append(...gds, status, caption);
  root.append(figure);
  return { figure, graphs: gds, status, caption };
}

/** Draws `figure()` in the shell's one graph, and again (paced) on every update. */
export async function runPlotFigure(
  shell: PlotShell,
  figure: () => Promise<{ traces: Trace[]; layout: Layout }> | { traces: Trace[]; layout: Layout },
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
    DRAG_PACING,
  );
  runner.request();
  await runner.idle();
  return {
    update() {
      runner.request();
    },
    idle: () => runner.idle(),
    dispose() {
      runner.dispose();
      if (Plotly) purgePlot(Plotly, gd);
      shell.figure.remove();
    },
  };
}
