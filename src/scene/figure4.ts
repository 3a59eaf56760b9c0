/**
 * fig=normal: the paper's Figure 4, live. The hemisphere of normals in the paper's frame (E = [0,0,1], L in
 * the xz-plane at the page's [L,E]) with a normal N and its angles φ (from −x) and θ (from +y) as arcs with
 * their values. N follows the hover channel (a point of Figure 5, a Table 3 location, a lab sphere), and
 * dragging N here (or the arrow keys) publishes it, so Figure 5 and the lab mark it. three.js where the
 * browser gives WebGL 2, else the same drawing in SVG (figure4-svg.ts) with a note.
 */
import type { FigureView, MountFigure } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import { fmt } from '../ui/format.ts';
import { getHover, onHover, setHover, type HoverNormal } from '../ui/hover.ts';
import { showMessage } from '../ui/message.ts';
import { hasWebGL2, NO_WEBGL } from '../ui/webgl.ts';
import {
  anglesAt,
  describeNormal,
  figure4Scene,
  sceneAngles,
  stepAngle,
  VIEW_HALF,
} from './figure4-geometry.ts';
import type { createFigure4Gl, Figure4Colours } from './figure4-gl.ts';
import { drawFigure4Svg } from './figure4-svg.ts';
import '../diagrams/diagrams.css';

/** Where N starts: off the plane of L and E, and across the line of sight, so that N and both arcs show. */
const START = { phiDeg: 130, thetaDeg: 55 };
const STEP = 1,
  BIG_STEP = 10;

const NOTE =
  'This browser gives the page no WebGL 2, so this figure is drawn in SVG instead: the same view, ' +
  'and N can still be dragged.';

/** Where a normal from the hover channel came from, for the readout. */
function fromText(h: HoverNormal): string {
  const where =
    h.source === 'surface' ? 'Figure 5' : h.source === 'table' ? 'a Table 3 location' : 'a lab sphere';
  return h.leDeg !== undefined && h.leDeg !== null
    ? `N from ${where}, found for [L,E] = ${fmt(h.leDeg, 0)}°`
    : `N from ${where}`;
}

/** The theme's colours, resolved (light-dark() and custom properties) by the browser. */
function readColours(host: HTMLElement): Figure4Colours {
  const probe = document.createElement('span');
  probe.hidden = true;
  host.append(probe);
  const read = (css: string) => {
    probe.style.color = css;
    return getComputedStyle(probe).color;
  };
  const c: Figure4Colours = {
    bg: read('var(--bg, #fdfcf9)'),
    panel: read('var(--hemisphere)'),
    rule: read('var(--rule, #d9d6cf)'),
    muted: read('var(--muted, #5b5b63)'),
    L: read('var(--vec-L)'),
    E: read('var(--vec-E)'),
    N: read('var(--vec-N)'),
  };
  probe.remove();
  return c;
}

/** fig=normal: Figure 4. */
export const mountNormal: MountFigure = async (root, store): Promise<FigureView> => {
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
  const stage = figure.querySelector('.figure4-stage') as HTMLElement;
  const svg = figure.querySelector('svg') as SVGSVGElement;
  const body = figure.querySelector('tbody') as HTMLTableSectionElement;
  const from = figure.querySelector('.figure4-from') as HTMLElement;
  const labels = ['φ (from −x)', 'θ (from +y)', 'N', '[L,E]', 'L', 'ρ = [R,E]', 'ν = [N,H]'];
  const cells = labels.map((text) => {
    const tr = body.insertRow();
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = text;
    tr.append(th);
    return tr.insertCell();
  });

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

  let angles: { phiDeg: number; thetaDeg: number } = { ...START },
    colours = readColours(figure),
    frame = 0;
  const initial = getHover();
  if (initial && initial.source !== 'figure4')
    angles = { phiDeg: initial.phiDeg, thetaDeg: initial.thetaDeg };

  const render = () => {
    frame = 0;
    const s = figure4Scene(store.get().le, angles.phiDeg, angles.thetaDeg);
    drawFigure4Svg(svg, s, gl === null);
    gl?.show(s, colours);
    const { rhoDeg, nuDeg } = sceneAngles(s);
    const texts = [
      `${fmt(s.phiDeg, 1)}°`,
      `${fmt(s.thetaDeg, 1)}°`,
      `[${s.N.map((c) => fmt(c, 3)).join(', ')}]`,
      `${fmt(s.leDeg, 1)}°`,
      `[${s.L.map((c) => fmt(c, 3)).join(', ')}]`,
      `${fmt(rhoDeg, 2)}°`,
      `${fmt(nuDeg, 2)}°`,
    ];
    texts.forEach((t, k) => void ((cells[k] as HTMLElement).textContent = t));
    svg.setAttribute('aria-label', `Figure 4: ${describeNormal(s)}`);
    figure.dataset.phi = String(s.phiDeg);
    figure.dataset.theta = String(s.thetaDeg);
  };
  const schedule = () => {
    frame ||= requestAnimationFrame(render);
  };

  /** Moves N here and tells the other views. */
  const moveTo = (a: { phiDeg: number; thetaDeg: number }) => {
    angles = a;
    from.textContent = '';
    setHover({ ...a, source: 'figure4' });
    schedule();
  };
  const stopHover = onHover((h) => {
    if (!h || h.source === 'figure4') return;
    const ok = (x: number) => Number.isFinite(x) && x >= 0 && x <= 180;
    if (!ok(h.phiDeg) || !ok(h.thetaDeg)) return;
    angles = { phiDeg: h.phiDeg, thetaDeg: h.thetaDeg };
    from.textContent = fromText(h);
    schedule();
  });

  const pointer = (e: PointerEvent): [number, number] => {
    const m = svg.getScreenCTM();
    if (!m) return [0, 0];
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
    return [p.x, -p.y];
  };
  let dragging = false;
  svg.addEventListener('pointerdown', (e) => {
    dragging = true;
    svg.setPointerCapture(e.pointerId);
    svg.focus({ preventScroll: true });
    e.preventDefault();
    moveTo(anglesAt(...pointer(e)));
  });
  svg.addEventListener('pointermove', (e) => {
    if (dragging) moveTo(anglesAt(...pointer(e)));
  });
  const end = () => void (dragging = false);
  svg.addEventListener('pointerup', end);
  svg.addEventListener('pointercancel', end);
  svg.addEventListener('keydown', (e) => {
    const by = e.shiftKey ? BIG_STEP : STEP;
    const { phiDeg, thetaDeg } = angles;
    if (e.key === 'ArrowLeft') moveTo({ phiDeg: stepAngle(phiDeg, -by), thetaDeg });
    else if (e.key === 'ArrowRight') moveTo({ phiDeg: stepAngle(phiDeg, by), thetaDeg });
    else if (e.key === 'ArrowUp') moveTo({ phiDeg, thetaDeg: stepAngle(thetaDeg, -by) });
    else if (e.key === 'ArrowDown') moveTo({ phiDeg, thetaDeg: stepAngle(thetaDeg, by) });
    else return;
    e.preventDefault();
  });

  const resizer = new ResizeObserver(() => {
    if (!gl) return;
    gl.resize(stage.clientWidth);
    gl.view.request();
  });
  resizer.observe(stage);
  if (gl) gl.resize(stage.clientWidth);
  render();
  gl?.view.draw();
  let disposed = false;
  return {
    update(_s: Readonly<State>, changed) {
      if (disposed) return;
      if (changed.has('theme')) colours = readColours(figure);
      if (changed.has('le') || changed.has('theme')) schedule();
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      cancelAnimationFrame(frame);
      resizer.disconnect();
      stopHover();
      gl?.view.dispose();
      figure.remove();
    },
  };
};
