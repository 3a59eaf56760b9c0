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
import { onNextFrame } from '../ui/frame.ts';
import { getHover, onHover, setHover, type HoverNormal } from '../ui/hover.ts';
import { describeNormal, figure4Scene, sceneAngles } from './figure4-geometry.ts';
import type { Figure4Colours } from './figure4-gl.ts';
import { attachFigure4Gl, figure4Layout } from './figure4-layout.ts';
import { bindNormalPointer, type NormalAngles } from './figure4-pointer.ts';
import { drawFigure4Svg } from './figure4-svg.ts';
import '../diagrams/diagrams.css';

/** Where N starts: off the plane of L and E, and across the line of sight, so that N and both arcs show. */
const START = { phiDeg: 130, thetaDeg: 55 };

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
  const layout = figure4Layout(root);
  const { figure, stage, svg, from, cells } = layout;
  const gl = await attachFigure4Gl(layout, store);
  let angles: NormalAngles = { ...START },
    colours = readColours(figure);
  const initial = getHover();
  if (initial && initial.source !== 'figure4')
    angles = { phiDeg: initial.phiDeg, thetaDeg: initial.thetaDeg };

  const render = () => {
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
  const frame = onNextFrame(render);

  // Moving N here tells the other views; a normal from them moves it here.
  bindNormalPointer(svg, {
    angles: () => angles,
    moveTo(a) {
      angles = a;
      from.textContent = '';
      setHover({ ...a, source: 'figure4' });
      frame.request();
    },
  });
  const stopHover = onHover((h) => {
    if (!h || h.source === 'figure4') return;
    const ok = (x: number) => Number.isFinite(x) && x >= 0 && x <= 180;
    if (!ok(h.phiDeg) || !ok(h.thetaDeg)) return;
    angles = { phiDeg: h.phiDeg, thetaDeg: h.thetaDeg };
    from.textContent = fromText(h);
    frame.request();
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
      if (changed.has('le') || changed.has('theme')) frame.request();
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      frame.cancel();
      resizer.disconnect();
      stopHover();
      gl?.view.dispose();
      figure.remove();
    },
  };
};
