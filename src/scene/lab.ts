/**
 * The sphere lab (figure "lab"): three exact spheres side by side, R.E | N.H | signed error, lit by one
 * light and seen from +z as in the paper. Dragging on a sphere moves the light so that the highlight
 * (R = E) follows the pointer; hovering reads the pixel out and marks it on all three spheres, and a
 * hovered point of the error surface is marked too. Draws on demand; settings only change uniforms.
 * The `lobe` setting (lobes.ts) swaps the three models for physically based ones, one of them drawn by
 * three.js's own MeshPhongMaterial (phong-panel.ts): that switch changes defines and builds or frees the
 * three.js sphere, a recompilation, not a per-frame change.
 */
import { Camera, Mesh, Scene } from 'three';
import { acosDeg, DEG, fromPaperFrame, normalFromAngles, vec3 } from '../math/index.ts';
import type { MountFigure } from '../figures/contract.ts';
import { PARAMS, type State } from '../state/params.ts';
import { createSphereMaterial, createViewportTriangle } from '../shaders/sphere-material.ts';
import { setModel, setSpecular, type Model } from '../shaders/specular-uniforms.ts';
import { createControls } from '../ui/controls.ts';
import { onHover, setHover, type HoverNormal } from '../ui/hover.ts';
import { createGlView } from './gl-view.ts';
import { createReadout, labValues, readoutRows } from './lab-readout.ts';
import { errorLegend } from './legend.ts';
import { azimuthBasis, eyeDistance, sphereLighting } from './lighting.ts';
import {
  isDifference,
  LOBE_PANELS,
  lobeCaption,
  panelTitle,
  peakOfNormalizedLobes,
  THREE_DIFFERENCE_CAPTION,
  type Lobe,
  type Panel,
} from './lobes.ts';
import { createPhongPanel, type PhongPanel } from './phong-panel.ts';
import { sphereHit, viewportOf, type SphereHit } from './sphere-hit.ts';
import './scene.css';

type Slot = 0 | 1 | 2;
const SLOTS: readonly Slot[] = [0, 1, 2];
/** One value per sphere. */
const perSlot = <T>(make: (k: Slot) => T): [T, T, T] => [make(0), make(1), make(2)];
const MAX_WIDTH = 960;

/** The sphere material's model for a panel; three.js's own sphere leaves its slot's material idle. */
const modelOf = (p: Panel): Model | null => (p === 'meshPhong' ? null : p);

/** Rounds to a parameter's step, as its slider would. */
function stepped(name: 'le' | 'az', v: number): number {
  const { step, min, max } = PARAMS[name];
  return Math.min(max, Math.max(min, Math.round(v / step) * step));
}

/** Mounts the lab into `root`; resolves once its first frame is drawn. */
export const mountLab: MountFigure = (root, store) => {
  const canvas = document.createElement('canvas');
  canvas.className = 'lab-canvas';
  const geometry = createViewportTriangle();
  let lobe: Lobe = store.get().lobe;
  let panels = LOBE_PANELS[lobe];
  const materials = perSlot((k) => createSphereMaterial(modelOf(panels[k]) ?? 're'));
  /** three.js's MeshPhongMaterial sphere, while the lobe setting shows it. */
  let phong: PhongPanel | null = null;
  const mesh = new Mesh(geometry, materials[0]);
  mesh.frustumCulled = false;
  const scene = new Scene().add(mesh);
  const camera = new Camera();
  let cell = 0;
  const view = createGlView(canvas, {
    name: 'lab',
    store,
    resources: { geometries: [geometry], materials },
    draw(renderer) {
      for (const k of SLOTS) {
        renderer.setViewport(k * cell, 0, cell, cell);
        renderer.setScissor(k * cell, 0, cell, cell);
        if (panels[k] === 'meshPhong' && phong) phong.draw(renderer);
        else {
          mesh.material = materials[k];
          renderer.render(scene, camera);
        }
      }
    },
    debug: {
      /** Draws now, so a test can read the drawing buffer in the same task. */
      draw: () => view.draw(),
      /** How many shader programs the renderer holds. */
      programs: () => view.renderer.info.programs?.length ?? 0,
    },
  });

  const element = document.createElement('div');
  element.className = 'lab';
  const heads = document.createElement('div');
  heads.className = 'lab-titles';
  const headEls = perSlot(() => heads.appendChild(document.createElement('div')));
  const stage = document.createElement('div');
  stage.className = 'lab-stage';
  const markers = SLOTS.map(() => {
    const m = document.createElement('div');
    m.className = 'lab-marker';
    m.hidden = true;
    return m;
  });
  // Faint silhouettes over the black spheres (CSS only: the canvas keeps the paper's pixel values).
  const outlines = SLOTS.map((k) => {
    const o = document.createElement('div');
    o.className = 'lab-outline';
    o.style.left = `${(100 * k) / 3}%`;
    return o;
  });
  stage.append(canvas, ...outlines, ...markers);
  const caption = document.createElement('p');
  caption.className = 'lab-caption';
  let readout = createReadout(readoutRows(lobe));
  const lobeControls = createControls(['lobe'], store, 'Models');
  const controls = createControls(['az'], store, 'Light');
  const hint = document.createElement('p');
  hint.className = 'lab-hint';
  hint.textContent =
    'Drag on a sphere to move the light: the highlight follows the pointer. Hover to read that pixel.';
  const settings = document.createElement('div');
  settings.className = 'lab-settings';
  settings.append(lobeControls.element, controls.element, hint);
  const below = document.createElement('div');
  below.className = 'lab-below';
  let legend = errorLegend();
  below.append(readout.element, settings, legend);
  element.append(heads, stage, caption, below);
  root.append(element);

  /** Switches the three models: defines, the three.js sphere, the readout's rows and the legend. */
  const applyLobe = (next: Lobe) => {
    lobe = next;
    panels = LOBE_PANELS[lobe];
    for (const k of SLOTS) {
      const model = modelOf(panels[k]);
      if (model) setModel(materials[k], model);
    }
    const wantPhong = panels.includes('meshPhong');
    if (wantPhong && !phong) phong = createPhongPanel();
    if (!wantPhong && phong) {
      phong.dispose();
      phong = null;
    }
    const nextReadout = createReadout(readoutRows(lobe));
    readout.element.replaceWith(nextReadout.element);
    readout = nextReadout;
    const nextLegend = errorLegend(lobe === 'three' ? THREE_DIFFERENCE_CAPTION : undefined);
    nextLegend.hidden = !panels.some(isDifference);
    legend.replaceWith(nextLegend);
    legend = nextLegend;
  };

  const apply = (s: Readonly<State>) => {
    const lighting = sphereLighting(s);
    const exposure = 1 / peakOfNormalizedLobes(s.r, s.f);
    for (const m of materials) {
      setSpecular(m, lighting);
      m.uniforms.uEyeDist.value = eyeDistance(s);
      m.uniforms.uExposure.value = exposure;
    }
    phong?.update(lighting, eyeDistance(s), exposure);
    SLOTS.forEach((k) => (headEls[k].textContent = panelTitle(panels[k], s)));
    const text = lobeCaption(lobe, s);
    caption.hidden = text === null;
    caption.textContent = text ?? '';
  };

  const resize = () => {
    const width = Math.min(root.clientWidth || MAX_WIDTH, MAX_WIDTH, 3 * (innerHeight - 110));
    const next = Math.max(60, Math.floor(width / 3));
    if (next === cell) return;
    cell = next;
    view.renderer.setSize(3 * cell, cell);
    element.style.setProperty('--lab-cell', `${cell}px`);
    view.request();
  };
  const resizer = new ResizeObserver(resize);
  resizer.observe(root);

  /** Shows the markers at viewport position p of every sphere (null hides them). */
  const mark = (p: readonly [number, number] | null) =>
    markers.forEach((m, k) => {
      m.hidden = p === null;
      if (p) {
        m.style.left = `${((k + (p[0] + 1) / 2) / 3) * 100}%`;
        m.style.top = `${((1 - p[1]) / 2) * 100}%`;
      }
    });

  /** The sphere point under a pointer event, with the viewport position it was found at. */
  const pick = (e: PointerEvent): { hit: SphereHit; p: [number, number] } | null => {
    const rect = canvas.getBoundingClientRect();
    const w = rect.width / 3;
    if (w <= 0) return null;
    const px = e.clientX - rect.left,
      k = Math.min(2, Math.max(0, Math.floor(px / w)));
    const p: [number, number] = [((px - k * w) / w) * 2 - 1, 1 - ((e.clientY - rect.top) / rect.height) * 2];
    const hit = sphereHit(p[0], p[1], eyeDistance(store.get()));
    return hit ? { hit, p } : null;
  };

  /** Puts the light where the highlight peaks at `hit`: L = M, the eye reflected about N. */
  const moveLight = ({ P: N, E }: SphereHit) => {
    const L = vec3.scaleAndAdd([0, 0, 0], vec3.scale([0, 0, 0], E, -1), N, 2 * vec3.dot(N, E));
    const le = stepped('le', acosDeg(L[2]));
    const az = Math.hypot(L[0], L[1]) > 1e-9 ? stepped('az', Math.atan2(L[1], -L[0]) / DEG) : store.get().az;
    store.set({ le, az });
  };

  let dragging = false;
  /** The hovered point, kept so the readout follows setting changes while the pointer rests. */
  let hovered: SphereHit | null = null;
  const showHovered = (s: Readonly<State>) => {
    if (!hovered) return;
    const v = labValues(hovered, sphereLighting(s), lobe, 1 / peakOfNormalizedLobes(s.r, s.f));
    readout.show(v);
    setHover({ phiDeg: v.phiDeg, thetaDeg: v.thetaDeg, source: 'sphere' });
  };
  const leave = () => {
    hovered = null;
    readout.show(null);
    mark(null);
    setHover(null);
  };
  const hover = (e: PointerEvent) => {
    const found = pick(e);
    if (!found) return leave();
    if (dragging) moveLight(found.hit);
    hovered = found.hit;
    mark(found.p);
    showHovered(store.get());
  };
  canvas.addEventListener('pointermove', hover);
  canvas.addEventListener('pointerdown', (e) => {
    if (!pick(e)) return;
    dragging = true;
    canvas.setPointerCapture(e.pointerId);
    hover(e);
  });
  const stop = () => (dragging = false);
  canvas.addEventListener('pointerup', stop);
  canvas.addEventListener('pointercancel', stop);
  canvas.addEventListener('pointerleave', () => {
    if (!dragging) leave();
  });

  /** Marks a normal hovered on the error surface, in the frame of the light seen from the centre. */
  const offHover = onHover((h: HoverNormal | null) => {
    if (h?.source === 'sphere') return;
    const s = store.get();
    const N = h
      ? fromPaperFrame([0, 0, 0], azimuthBasis(s.az), normalFromAngles([0, 0, 0], h.phiDeg, h.thetaDeg))
      : null;
    mark(N ? viewportOf(N, eyeDistance(s)) : null);
  });

  view.onDispose(() => {
    phong?.dispose();
    resizer.disconnect();
    offHover();
    controls.dispose();
    lobeControls.dispose();
    element.remove();
  });
  applyLobe(lobe);
  apply(store.get());
  resize();
  view.draw();
  return Promise.resolve({
    update(s) {
      if (view.disposed) return;
      if (s.lobe !== lobe) applyLobe(s.lobe);
      apply(s);
      showHovered(s);
      view.request();
    },
    dispose: () => view.dispose(),
  });
};
