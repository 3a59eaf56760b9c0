/**
 * The lab's layout, shared by the WebGL lab (lab.ts) and its CPU drawing (cpu-figures.ts): the panel
 * titles, the stage (the canvas, faint sphere outlines, hover markers), the caption, and below them the
 * readout, the settings and the error legend.
 */
import type { Store } from '../state/store.ts';
import { createControls } from '../ui/controls.ts';
import { errorLegend } from './legend.ts';

/** The lab's elements, and what changes in them. */
export interface LabLayout {
  element: HTMLElement;
  /** The three panel titles. */
  heads: [HTMLElement, HTMLElement, HTMLElement];
  caption: HTMLElement;
  /** Shows the markers at viewport position p of every sphere (null hides them). */
  mark(p: readonly [number, number] | null): void;
  /** Puts `el` where the readout goes (replacing the previous one). */
  setReadout(el: HTMLElement): void;
  /** Replaces the error legend with `el`. */
  setLegend(el: HTMLElement): void;
  dispose(): void;
}

/**
 * What the layout holds: the WebGL lab has the lobe menu, the hint and hover, and sets its legend for the
 * lobes shown (setLegend); the CPU lab only the light, and the paper's legend from the start.
 */
export interface LabLayoutOptions {
  interactive: boolean;
}

/** Three absolutely placed overlays over the three spheres, of class `className`. */
function overlays(className: string): HTMLElement[] {
  return [0, 1, 2].map((k) => {
    const el = document.createElement('div');
    el.className = className;
    el.style.left = `${(100 * k) / 3}%`;
    return el;
  });
}

/** Builds the lab's layout around `canvas` and appends it to `root`. */
export function createLabLayout(
  root: HTMLElement,
  canvas: HTMLCanvasElement,
  store: Store,
  o: LabLayoutOptions,
): LabLayout {
  const element = document.createElement('div');
  element.className = 'lab';
  const titles = document.createElement('div');
  titles.className = 'lab-titles';
  const head = () => titles.appendChild(document.createElement('div'));
  const heads: LabLayout['heads'] = [head(), head(), head()];
  const stage = document.createElement('div');
  stage.className = 'lab-stage';
  const markers = o.interactive ? overlays('lab-marker') : [];
  for (const m of markers) m.hidden = true;
  // Faint silhouettes over the black spheres (CSS only: the canvas keeps the paper's pixel values).
  stage.append(canvas, ...overlays('lab-outline'), ...markers);
  const caption = document.createElement('p');
  caption.className = 'lab-caption';
  caption.hidden = true;
  const controls = [
    ...(o.interactive ? [createControls(['lobe'], store, 'Models')] : []),
    createControls(['az'], store, 'Light'),
  ];
  const settings = document.createElement('div');
  settings.className = 'lab-settings';
  settings.append(...controls.map((c) => c.element));
  if (o.interactive) {
    const hint = settings.appendChild(document.createElement('p'));
    hint.className = 'lab-hint';
    hint.textContent =
      'Drag on a sphere to move the light: the highlight follows the pointer. Hover to read that pixel.';
  }
  const readout: HTMLElement = document.createElement('div');
  let legend: HTMLElement = o.interactive ? document.createElement('div') : errorLegend();
  const below = document.createElement('div');
  below.className = 'lab-below';
  below.append(readout, settings, legend);
  element.append(titles, stage, caption, below);
  root.append(element);
  let readoutEl = readout;
  return {
    element,
    heads,
    caption,
    mark(p) {
      markers.forEach((m, k) => {
        m.hidden = p === null;
        if (!p) return;
        m.style.left = `${((k + (p[0] + 1) / 2) / 3) * 100}%`;
        m.style.top = `${((1 - p[1]) / 2) * 100}%`;
      });
    },
    setReadout(el) {
      readoutEl.replaceWith(el);
      readoutEl = el;
    },
    setLegend(el) {
      legend.replaceWith(el);
      legend = el;
    },
    dispose() {
      for (const c of controls) c.dispose();
      element.remove();
    },
  };
}
