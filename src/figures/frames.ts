/**
 * Each figure's frames (CSS px), the part of its registry row (registry.ts) that renh-figure.js needs: kept
 * apart so that the custom element loads no title, loader or parameter list.
 */
import type { FigureName } from './names.ts';

/** A frame size in CSS px. */
export interface FrameSize {
  readonly width: number;
  readonly height: number;
}

/** How big a frame a figure needs. */
export interface FigureFrames {
  /** A frame it fills at its natural size (its aspect ratio is the custom element's default). */
  readonly frame: FrameSize;
  /** The smallest frame it is legible in: the embedding guide lists it; below it labels thin out or it falls back. */
  readonly minFrame: FrameSize;
  /** It scrolls (rather than shrinks) in a frame smaller than `frame`: a table's rows stay readable. */
  readonly scrolls?: true;
  /** It lays itself out again in a frame of any size (a plot's compact layout) rather than being scaled. */
  readonly relayouts?: true;
}

/** The frames of every figure. */
export const FRAMES: Readonly<Record<FigureName, FigureFrames>> = {
  vectors: { frame: { width: 640, height: 520 }, minFrame: { width: 360, height: 320 } },
  lab: { frame: { width: 640, height: 600 }, minFrame: { width: 640, height: 600 } },
  sphere: { frame: { width: 300, height: 300 }, minFrame: { width: 120, height: 120 } },
  grid: { frame: { width: 640, height: 540 }, minFrame: { width: 400, height: 340 } },
  quadrics: { frame: { width: 640, height: 260 }, minFrame: { width: 460, height: 200 } },
  normal: { frame: { width: 640, height: 560 }, minFrame: { width: 360, height: 340 } },
  surface: { frame: { width: 640, height: 480 }, minFrame: { width: 400, height: 300 }, relayouts: true },
  heatmap: { frame: { width: 640, height: 480 }, minFrame: { width: 320, height: 260 }, relayouts: true },
  table1: { frame: { width: 640, height: 840 }, minFrame: { width: 320, height: 240 }, scrolls: true },
  table2: { frame: { width: 640, height: 760 }, minFrame: { width: 320, height: 240 }, scrolls: true },
  table3: { frame: { width: 640, height: 960 }, minFrame: { width: 320, height: 240 }, scrolls: true },
  fcurve: { frame: { width: 640, height: 400 }, minFrame: { width: 320, height: 240 }, relayouts: true },
  table2curve: { frame: { width: 640, height: 400 }, minFrame: { width: 320, height: 260 }, relayouts: true },
  bestf: { frame: { width: 640, height: 640 }, minFrame: { width: 480, height: 560 }, relayouts: true },
  distance: { frame: { width: 640, height: 800 }, minFrame: { width: 480, height: 720 }, relayouts: true },
  reference: { frame: { width: 640, height: 680 }, minFrame: { width: 480, height: 600 }, relayouts: true },
  identity: { frame: { width: 640, height: 420 }, minFrame: { width: 480, height: 360 } },
};
