/**
 * The sphere lab (figure "lab"): three exact spheres, R.E | N.H | signed error (or, with the
 * `lobe` setting, physically based lobes, one drawn by three.js's own MeshPhongMaterial), seen from +z as
 * in the paper, in a row or as an embed's frame suits (lab-arrange.ts). Its layout is lab-layout.ts, its
 * pointer lab-pointer.ts; this file holds the drawing and the fitting.
 */
import { Camera, Mesh, Scene, type WebGLRenderer } from 'three';
import { fromPaperFrame, normalFromAngles } from '../math/index.ts';
import type { MountFigure } from '../figures/contract.ts';
import type { State } from '../state/params.ts';
import type { Store } from '../state/store.ts';
import { createSphereMaterial, createViewportTriangle } from '../shaders/sphere-material.ts';
import { setModel, setSpecular, type Model } from '../shaders/specular-uniforms.ts';
import { onHover, setHover, type HoverNormal } from '../ui/hover.ts';
import { fittedBox } from '../ui/fitted.ts';
import { createGlView, type GlView } from './gl-view.ts';
import { createReadout, labValues, readoutRows } from './lab-readout.ts';
import { arrangeLab, bestArrangement, cellSide, type LabArrangement, type LabGrid } from './lab-arrange.ts';
import { createLabLayout, type LabLayout } from './lab-layout.ts';
import { bindLabPointer } from './lab-pointer.ts';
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
import { viewportOf, type SphereHit } from './sphere-hit.ts';
import './scene.css';

type Slot = 0 | 1 | 2;
const SLOTS: readonly Slot[] = [0, 1, 2];
/** One value per sphere. */
const perSlot = <T>(make: (k: Slot) => T): [T, T, T] => [make(0), make(1), make(2)];
const MAX_WIDTH = 1600;

/** The sphere material's model for a panel; three.js's own sphere leaves its slot's material idle. */
const modelOf = (p: Panel): Model | null => (p === 'meshPhong' ? null : p);

/** The lab's three spheres: one material per slot, and three.js's MeshPhongMaterial sphere when shown. */
class LabSpheres {
  readonly geometry = createViewportTriangle();
  readonly materials: ReturnType<typeof createSphereMaterial>[];
  readonly mesh: Mesh;
  readonly scene: Scene;
  readonly camera = new Camera();
  panels: readonly Panel[];
  phong: PhongPanel | null = null;
  grid: LabGrid | null = null;

  constructor(public lobe: Lobe) {
    this.panels = LOBE_PANELS[lobe];
    this.materials = perSlot((k) => createSphereMaterial(modelOf(this.panels[k] as Panel) ?? 're'));
    this.mesh = new Mesh(this.geometry, this.materials[0]);
    this.mesh.frustumCulled = false;
    this.scene = new Scene().add(this.mesh);
  }

  /** Draws the three spheres where the grid puts them: each cell black, its sphere in its own viewport. */
  draw(renderer: WebGLRenderer): void {
    const grid = this.grid;
    if (!grid) return;
    // three.js counts viewports from the canvas' bottom left, the grid from its top left.
    const up = (b: { x: number; y: number; width: number; height: number }) =>
      [b.x, grid.height - b.y - b.height, b.width, b.height] as const;
    for (const k of SLOTS) {
      renderer.setScissor(...up(grid.cells[k]));
      renderer.setClearAlpha(1);
      renderer.clear();
      renderer.setClearAlpha(0);
      renderer.setViewport(...up(grid.spheres[k]));
      renderer.setScissor(...up(grid.spheres[k]));
      if (this.panels[k] === 'meshPhong' && this.phong) this.phong.draw(renderer);
      else {
        this.mesh.material = this.materials[k] as (typeof this.materials)[number];
        renderer.render(this.scene, this.camera);
      }
    }
  }

  /** Starts linking each sphere's program (the GPU process compiles while the page goes on; three.js waits at the first draw). */
  compile(renderer: WebGLRenderer): void {
    for (const m of this.materials) {
      this.mesh.material = m;
      renderer.compile(this.scene, this.camera);
    }
  }

  /** Switches the models: defines (a recompilation), and builds or frees the three.js sphere. */
  setLobe(lobe: Lobe): void {
    this.lobe = lobe;
    this.panels = LOBE_PANELS[lobe];
    for (const k of SLOTS) {
      const model = modelOf(this.panels[k] as Panel);
      if (model) setModel(this.materials[k] as (typeof this.materials)[number], model);
    }
    const wantPhong = this.panels.includes('meshPhong');
    if (wantPhong && !this.phong) this.phong = createPhongPanel();
    if (!wantPhong && this.phong) {
      this.phong.dispose();
      this.phong = null;
    }
  }

  /** Sets the lighting, the eye distance and the lobes' exposure from the state (uniforms only). */
  apply(s: Readonly<State>): void {
    const lighting = sphereLighting(s);
    const exposure = 1 / peakOfNormalizedLobes(s.r, s.f);
    for (const m of this.materials) {
      setSpecular(m, lighting);
      m.uniforms.uEyeDist.value = eyeDistance(s);
      m.uniforms.uExposure.value = exposure;
    }
    this.phong?.update(lighting, eyeDistance(s), exposure);
  }
}

/** The lab's texts and readout: titles, caption, legend and the hovered pixel's values (built by setLobe). */
function labText(layout: LabLayout, spheres: LabSpheres) {
  let readout: ReturnType<typeof createReadout> | null = null;
  let hovered: SphereHit | null = null;
  return {
    /** The readout's rows and the legend for the lobes shown. */
    setLobe() {
      readout = createReadout(readoutRows(spheres.lobe));
      layout.setReadout(readout.element);
      const legend = errorLegend(spheres.lobe === 'three' ? THREE_DIFFERENCE_CAPTION : undefined);
      legend.hidden = !spheres.panels.some(isDifference);
      layout.setLegend(legend);
    },
    /** The titles, the caption and the hovered point's values for `s`. */
    show(s: Readonly<State>) {
      SLOTS.forEach((k) => (layout.heads[k].textContent = panelTitle(spheres.panels[k] as Panel, s)));
      const text = lobeCaption(spheres.lobe, s);
      layout.caption.hidden = text === null;
      layout.caption.textContent = text ?? '';
      if (!hovered) return;
      const v = labValues(hovered, sphereLighting(s), spheres.lobe, 1 / peakOfNormalizedLobes(s.r, s.f));
      readout?.show(v);
      setHover({ phiDeg: v.phiDeg, thetaDeg: v.thetaDeg, source: 'sphere' });
    },
    hover(hit: SphereHit | null) {
      hovered = hit;
      if (!hit) {
        readout?.show(null);
        setHover(null);
      }
    },
  };
}

/** Room for what lies under or beside the spheres (caption, readout, settings, legend), and 8 px of air. */
const AIR = 8;

/**
 * The room the lab has for its spheres in `root`: its content width, and in a fitted box (an embed's frame,
 * ui/fitted.ts) also a height. In a box wider than tall the readout, settings and legend go beside the
 * spheres (class lab-beside), else under them.
 */
function roomIn(root: HTMLElement, layout: LabLayout): { w: number; h: number; framed: boolean } {
  const box = fittedBox(root);
  if (!box) return { w: root.clientWidth || MAX_WIDTH, h: innerHeight - 90, framed: false };
  const { width: w, height: inner } = box;
  const { element, caption, below } = layout;
  const beside = getComputedStyle(below).display !== 'none' && w > 1.1 * inner;
  element.classList.toggle('lab-beside', beside);
  const stage = element.querySelector<HTMLElement>('.lab-stage');
  if (!beside)
    return { w, h: inner - (element.offsetHeight - (stage?.offsetHeight ?? 0)) - AIR, framed: true };
  const under = caption.hidden ? 0 : caption.offsetHeight + AIR;
  return { w: w - below.offsetWidth - 2 * AIR, h: inner - under - AIR, framed: true };
}

/**
 * Sizes the lab to `root`: in an embed's frame, the arrangement (row, triangle or column) with the largest
 * spheres the frame holds; in the article, a row at most MAX_WIDTH wide that fits the window's height.
 */
function fitLab(root: HTMLElement, view: GlView, spheres: LabSpheres, layout: LabLayout) {
  const resize = () => {
    const { w, h, framed } = roomIn(root, layout);
    const choices: readonly LabArrangement[] = framed ? ['row', 'triangle', 'column'] : ['row'];
    let title = layout.titleHeight(Math.floor(Math.min(w, MAX_WIDTH) / 3));
    const a = bestArrangement(choices, Math.min(w, MAX_WIDTH), h, title, spheres.grid?.arrangement);
    const side = (t: number) => Math.max(60, cellSide(a, Math.min(w, MAX_WIDTH), h, t));
    title = layout.titleHeight(side(title));
    const grid = arrangeLab(a, side(title), title);
    const old = spheres.grid;
    layout.place(grid);
    if (old && JSON.stringify(old) === JSON.stringify(grid)) return;
    spheres.grid = grid;
    view.renderer.setSize(grid.width, grid.height);
    view.request();
  };
  const resizer = new ResizeObserver(resize);
  resizer.observe(root);
  resize();
  return { refit: resize, stop: () => resizer.disconnect() };
}

/** Marks a normal hovered on the error surface, in the frame of the light seen from the centre. */
function markSurfaceHover(layout: LabLayout, store: Store): () => void {
  return onHover((h: HoverNormal | null) => {
    if (h?.source === 'sphere') return;
    const s = store.get();
    const N = h
      ? fromPaperFrame([0, 0, 0], azimuthBasis(s.az), normalFromAngles([0, 0, 0], h.phiDeg, h.thetaDeg))
      : null;
    layout.mark(N ? viewportOf(N, eyeDistance(s)) : null);
  });
}

/** Mounts the lab into `root`; resolves once its first frame is drawn. */
export const mountLab: MountFigure = (root, store) => {
  const canvas = document.createElement('canvas');
  canvas.className = 'lab-canvas';
  const spheres = new LabSpheres(store.get().lobe);
  const view = createGlView(canvas, {
    name: 'lab',
    store,
    resources: { geometries: [spheres.geometry], materials: spheres.materials },
    draw: (renderer) => spheres.draw(renderer),
    transparent: true,
    debug: {
      /** Draws now, so a test can read the drawing buffer in the same task. */
      draw: () => view.draw(),
      /** How many shader programs the renderer holds. */
      programs: () => view.renderer.info.programs?.length ?? 0,
      /** Where the spheres are on the canvas (lab-arrange.ts). */
      grid: () => spheres.grid,
    },
  });
  spheres.setLobe(spheres.lobe);
  spheres.apply(store.get());
  spheres.compile(view.renderer);
  const layout = createLabLayout(root, canvas, store, { interactive: true });
  const text = labText(layout, spheres);
  bindLabPointer(canvas, store, () => spheres.grid, {
    hover(hit, p) {
      text.hover(hit);
      layout.mark(p);
      text.show(store.get());
    },
    leave() {
      text.hover(null);
      layout.mark(null);
    },
  });
  const offHover = markSurfaceHover(layout, store);
  // Titles, readout and legend are in place before the first fit, so the canvas is sized once.
  text.setLobe();
  text.show(store.get());
  const fit = fitLab(root, view, spheres, layout);
  view.onDispose(() => {
    spheres.phong?.dispose();
    fit.stop();
    offHover();
    layout.dispose();
  });
  view.draw();
  return Promise.resolve({
    update(s) {
      if (view.disposed) return;
      if (s.lobe !== spheres.lobe) {
        spheres.setLobe(s.lobe);
        text.setLobe();
      }
      spheres.apply(s);
      text.show(s);
      // The titles' text may wrap to another number of lines.
      fit.refit();
      view.request();
    },
    dispose: () => view.dispose(),
  });
};
