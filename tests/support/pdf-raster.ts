/**
 * PDF pages as pixels, for the print test: poppler's `pdftoppm` (Debian's poppler-utils) rasterises
 * them into PPM files, read here without an image library. `pdftoppmPath()` says whether it is installed.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

/** One rasterised page: width, height and RGB bytes. */
export interface Raster {
  width: number;
  height: number;
  rgb: Uint8Array;
}

/** The pdftoppm executable on the PATH, or null. */
export function pdftoppmPath(): string | null {
  try {
    return execFileSync('sh', ['-c', 'command -v pdftoppm'], { encoding: 'utf8' }).trim() || null;
  } catch {
    return null;
  }
}

/** Reads a binary PPM (P6, maxval 255). */
function readPpm(bytes: Buffer): Raster {
  const header = /^P6\s+(\d+)\s+(\d+)\s+255\s/.exec(bytes.subarray(0, 64).toString('latin1'));
  if (!header) throw new Error('not a P6 PPM with maxval 255');
  const width = Number(header[1]),
    height = Number(header[2]);
  return {
    width,
    height,
    rgb: new Uint8Array(bytes.subarray(header[0].length, header[0].length + width * height * 3)),
  };
}

/** Every page of `pdf` at `dpi`, in order. */
export function rasterise(pdf: Buffer, dpi: number): Raster[] {
  const dir = mkdtempSync(join(tmpdir(), 'renh-pdf-'));
  try {
    writeFileSync(join(dir, 'doc.pdf'), pdf);
    execFileSync('pdftoppm', ['-r', String(dpi), join(dir, 'doc.pdf'), join(dir, 'page')]);
    return readdirSync(dir)
      .filter((f) => f.endsWith('.ppm'))
      .sort()
      .map((f) => readPpm(readFileSync(join(dir, f))));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The share of a page's pixels that are drawn in mid tones or colour: neither paper white nor flat black. */
export function midToneShare(page: Raster): number {
  const { rgb } = page;
  let mid = 0;
  for (let i = 0; i < rgb.length; i += 3) {
    const r = rgb[i] as number,
      g = rgb[i + 1] as number,
      b = rgb[i + 2] as number;
    const hi = Math.max(r, g, b),
      lo = Math.min(r, g, b);
    if ((hi > 40 && hi < 215) || hi - lo > 40) mid++;
  }
  return mid / (rgb.length / 3);
}
