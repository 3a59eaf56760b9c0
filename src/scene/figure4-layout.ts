/**
 * Figure 4's layout: the stage (the three.js canvas when the browser gives WebGL 2, under the SVG layer),
 * the readout, where N came from, the help and the caption.
 */
import type { Store } from '../state/store.ts';
import { showMessage } from '../ui/message.ts';
import { hasWebGL2, NO_WEBGL } from '../ui/webgl.ts';
import { VIEW_HALF } from './figure4-geometry.ts';
import type { createFigure4Gl } from './figure4-gl.ts';
import { BIG_STEP, STEP } from './figure4-pointer.ts';

/** The readout's row labels, in the order of its values. */
const LABELS = ['φ (from −x)', 'θ (from +y)', 'N', '[L,E]', 'L', 'ρ = [R,E]', 'ν = [N,H]'];

const NOTE =
  'This browser gives the page no WebGL 2, so this figure is drawn in SVG instead: the same view, ' +
  'and N can still be dragged.';

/** Figure 4's elements. */
export interface Figure4Layout {
  figure: HTMLElement;
  stage: HTMLElement;
  svg: SVGSVGElement;
  /** Where N came from. */
  from: HTMLElement;
  /** The readout's value cells, one per row. */
  cells: HTMLTableCellElement[];
}

/** Builds Figure 4's layout and appends it to `root`. */
export function figure4Layout(root: HTMLElement): Figure4Layout {
  const figure = document.createElement('figure');
  figure.className = 'figure4';
  const v = VIEW_HALF;
  figure.innerHTML = `
    <div class="figure4-body">
      <div class="figure4-stage">
        <svg class="figure4-overlay" viewBox="${-v} ${-v} ${2 * v} ${2 * v}" tabindex="0" role="img"></svg>
      </div>
      <div class="figure4-side">
        <table class="figure4-readout"><tbody></tbody></table>
        <p class="figure4-from" aria-live="polite"></p>
        <p class="figure4-help">Drag N over the hemisphere. With the keyboard: focus the figure, ← and →
          change φ, ↑ and ↓ change θ (${STEP}°, ${BIG_STEP}° with Shift). Hovering Figure 5, a Table 3
          location or a lab sphere moves N here; moving N here marks it on Figure 5 and the lab.</p>
      </div>
    </div>
    <figcaption>Figure 4. The normal’s angles in the paper’s frame: E = [0, 0, 1] along +z, L = [−sin a, 0,
      cos a] in the xz-plane on the −x side (a = [L,E]), and the normals facing the eye on the hemisphere
      N_z ≥ 0, N(φ, θ) = [−sin θ cos φ, cos θ, sin θ sin φ]: φ is measured from −x (in the xz-plane, to N’s
      foot), θ from +y, both from 0° to 180°.</figcaption>`;
  root.append(figure);
  const body = figure.querySelector('tbody') as HTMLTableSectionElement;
  const cells = LABELS.map((text) => {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = text;
    tr.append(th);
    return tr.insertCell();
  });
  return {
    figure,
    stage: figure.querySelector('.figure4-stage') as HTMLElement,
    svg: figure.querySelector('svg') as SVGSVGElement,
    from: figure.querySelector('.figure4-from') as HTMLElement,
    cells,
  };
}

/** The three.js drawing on a canvas in the stage, or null (with a note) when the browser gives no WebGL 2. */
export async function attachFigure4Gl(
  { figure, stage }: Figure4Layout,
  store: Store,
): Promise<ReturnType<typeof createFigure4Gl> | null> {
  let gl: ReturnType<typeof createFigure4Gl> | null = null;
  if (hasWebGL2()) {
    const canvas = document.createElement('canvas');
    canvas.className = 'figure4-canvas';
    stage.prepend(canvas);
    try {
      gl = (await import('./figure4-gl.ts')).createFigure4Gl(canvas, store);
    } catch (err) {
      if (!(err instanceof Error && err.message === NO_WEBGL)) throw err;
      canvas.remove();
    }
  }
  if (!gl) showMessage(figure, NOTE, 'figure-note');
  figure.dataset.renderer = gl ? 'webgl' : 'svg';
  return gl;
}
