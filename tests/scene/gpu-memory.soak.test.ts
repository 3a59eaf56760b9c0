/**
 * The three.js figures soaked: GPU memory back where it started after 200 parameter changes, and no
 * geometries or textures left after a teardown (npm run test:soak).
 */
import { describe, expect, inject } from 'vitest';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

describe('GPU memory', () => {
  for (const fig of ['lab', 'sphere', 'grid', 'quadrics']) {
    it(`${fig}: unchanged by 200 parameter changes, and 0 geometries and textures after teardown`, async ({
      page,
    }) => {
      // A small window keeps the software-rendered frames short (the canvases follow its size).
      await page.setViewportSize({ width: 360, height: 320 });
      await openFigure(page, inject('baseUrl'), `fig=${fig}`);
      const result = await page.evaluate(async (name) => {
        const hook = window.__renhDebug?.[name];
        if (!hook) throw new Error(`no test hook for ${name}`);
        const frame = () => new Promise((r) => requestAnimationFrame(r));
        const start = hook.memory(),
          framesBefore = hook.frames();
        const models = ['re', 'nh', 'error'] as const;
        for (let i = 0; i < 200; i++) {
          hook.set({
            le: (i * 7) % 181,
            az: ((i * 13) % 360) - 180,
            r: 1 + (i % 50),
            f: 1 + (i % 6),
            cutoff: i % 2 === 0,
            eye: i % 3 === 0 ? 'near' : 'inf',
            light: i % 4 === 0 ? 'point' : 'directional',
            model: models[i % 3],
            size: 64 + (i % 4) * 16,
          });
          await frame();
        }
        const after = hook.memory(),
          drawn = hook.frames() - framesBefore;
        hook.dispose();
        return { start, after, drawn, end: hook.memory() };
      }, fig);
      expect(result.after).toEqual(result.start);
      expect(result.drawn).toBeGreaterThan(0);
      expect(result.end).toEqual({ geometries: 0, textures: 0 });
    });
  }
});
