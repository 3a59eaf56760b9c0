/**
 * Every figure fitted to a frame of 240×180, 640×480 and 1600×1200: no scroll bars unless its row says it
 * scrolls (the tables), no text outside the frame, and a drawing over half the frame at least.
 */
import { describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES, figureRow } from '../../src/figures/registry.ts';
import { collectErrors, openFigure, useBrowser } from '../browser/browser.ts';

const browser = useBrowser();

const SIZES = [
  [240, 180],
  [640, 480],
  [1600, 1200],
] as const;

describe('embedded figures fit their frame', () => {
  for (const [width, height] of SIZES)
    it(`at ${width}×${height}`, async () => {
      const page = await browser().context.newPage();
      await page.setViewportSize({ width, height });
      const errors = collectErrors(page);
      const failures: string[] = [];
      for (const fig of FIGURE_NAMES) {
        await openFigure(page, inject('baseUrl'), `fig=${fig}`);
        // The refit after the first draw runs on a timer.
        await page.waitForTimeout(300);
        const r = await page.evaluate(() => {
          const W = innerWidth,
            H = innerHeight;
          const body = document.querySelector<HTMLElement>('.figure-body')!;
          const page = document.scrollingElement!;
          const scrolls =
            body.scrollHeight > body.clientHeight + 1 ||
            body.scrollWidth > body.clientWidth + 1 ||
            page.scrollHeight > H + 1 ||
            page.scrollWidth > W + 1;
          const outside: string[] = [];
          const walker = document.createTreeWalker(body, NodeFilter.SHOW_TEXT);
          for (let n = walker.nextNode(); n; n = walker.nextNode()) {
            if (!n.textContent?.trim()) continue;
            const range = document.createRange();
            range.selectNodeContents(n);
            const rc = range.getBoundingClientRect();
            if (rc.width === 0 || rc.height === 0) continue;
            if (rc.left < -1 || rc.top < -1 || rc.right > W + 1 || rc.bottom > H + 1)
              outside.push(n.textContent.trim().slice(0, 20));
          }
          // The drawing: the union of the figure's canvases, plots' SVGs and tables, within the frame.
          let x0 = W,
            y0 = H,
            x1 = 0,
            y1 = 0;
          for (const el of body.querySelectorAll('canvas, svg, table')) {
            const rc = el.getBoundingClientRect();
            if (rc.width < 2 || rc.height < 2) continue;
            x0 = Math.min(x0, Math.max(0, rc.left));
            y0 = Math.min(y0, Math.max(0, rc.top));
            x1 = Math.max(x1, Math.min(W, rc.right));
            y1 = Math.max(y1, Math.min(H, rc.bottom));
          }
          const cover = x1 > x0 && y1 > y0 ? ((x1 - x0) * (y1 - y0)) / (W * H) : 0;
          return { scrolls, outside, cover };
        });
        const row = figureRow(fig);
        // Every figure, every frame: no scroll bars or text outside it (unless the figure scrolls, as its row
        // documents), and a drawing that covers at least half of it.
        const check = (bad: boolean, says: string) => void (bad && failures.push(`${fig}: ${says}`));
        check(!row.scrolls && r.scrolls, 'scroll bars');
        check(
          !row.scrolls && r.outside.length > 0,
          `text outside the frame: ${r.outside.slice(0, 3).join(' | ')}`,
        );
        check(r.cover < 0.5, `the drawing covers ${(r.cover * 100).toFixed(0)}% of the frame`);
      }
      expect(failures).toEqual([]);
      expect(errors).toEqual([]);
      await page.close();
    });
});
