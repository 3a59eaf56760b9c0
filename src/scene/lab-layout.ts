/**
 * The lab's layout, shared by the WebGL lab (lab.ts) and its CPU drawing (cpu-figures.ts): the panel
 * titles, the stage (the canvas, faint sphere outlines, hover markers), the caption, and below them the
 * readout, the settings and the error legend.
 */
import type { Store } from '../state/store.ts';
import { createControls } from '../ui/controls.ts';
import type { LabBox, LabGrid } from './lab-arrange.ts';
import { errorLegend } from './legend.ts';

/** The lab's elements, and what changes in them. */
export interface LabLayout {
  element: HTMLElement;
  /** The three panel titles. */
  heads: [HTMLElement, HTMLElement, HTMLElement];
  caption: HTMLElement;
  /** What goes under the spheres (or beside them, class lab-beside): the readout, settings and legend. */
  below: HTMLElement;
  /** Places the titles, the outlines and the markers where `grid` puts the spheres. */
  place(grid: LabGrid): void;
  /** The height of the tallest title at a cell's width (CSS px). */
  titleHeight(cell: number): number;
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

/** Three absolutely placed overlays, one per sphere, of class `className`. */
function overlays(className: string): HTMLElement[] {
  return [0, 1, 2].map(() => {
    const el = document.createElement('div');
    el.className = className;
    return el;
  });
}

/** Puts `el` over `box` (CSS px from the stage's top left). */
function placeOver(el: HTMLElement, box: LabBox): void {
  Object.assign(el.style, {
    left: `${box.x}px`,
    top: `${box.y}px`,
    width: `${box.width}px`,
    height: `${box.height}px`,
  });
}

/** The lab's settings: the lobe menu and the hint (interactive only), and the light's azimuth. */
function labSettings(store: Store, o: LabLayoutOptions) {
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
  return { settings, controls };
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
  const outlines = overlays('lab-outline');
  // The titles lie in their bands of the canvas (transparent there), each over its sphere.
  stage.append(canvas, titles, ...outlines, ...markers);
  let placed: LabGrid | null = null;
  const caption = document.createElement('p');
  caption.className = 'lab-caption';
  caption.hidden = true;
  const { settings, controls } = labSettings(store, o);
  const readout: HTMLElement = document.createElement('div');
  let legend: HTMLElement = o.interactive ? document.createElement('div') : errorLegend();
  const below = document.createElement('div');
  below.className = 'lab-below';
  below.append(readout, settings, legend);
  element.append(stage, caption, below);
  root.append(element);
  let readoutEl = readout;
  return {
    element,
    heads,
    caption,
    below,
    place(grid) {
      placed = grid;
      element.style.setProperty('--lab-width', `${grid.width}px`);
      Object.assign(stage.style, { width: `${grid.width}px`, height: `${grid.height}px` });
      grid.heads.forEach((b, k) => placeOver(heads[k as 0 | 1 | 2], b));
      grid.spheres.forEach((b, k) => placeOver(outlines[k] as HTMLElement, b));
    },
    titleHeight(cell) {
      for (const h of heads) Object.assign(h.style, { width: `${cell}px`, height: '' });
      return Math.max(...heads.map((h) => h.offsetHeight));
    },
    mark(p) {
      markers.forEach((m, k) => {
        const box = placed?.spheres[k];
        m.hidden = p === null || !box;
        if (!p || !box) return;
        m.style.left = `${box.x + ((p[0] + 1) / 2) * box.width}px`;
        m.style.top = `${box.y + ((1 - p[1]) / 2) * box.height}px`;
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
