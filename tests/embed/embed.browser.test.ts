/**
 * embed.html as a docs author and a hostile link would use it: garbled and hostile parameters change
 * nothing but the figure's parameters (clamped or defaulted, with a visible note), never the page.
 */
import { describe, expect, inject } from 'vitest';
import { FIGURE_NAMES, figureRow } from '../../src/figures/registry.ts';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

const HOSTILE = [
  'le=%3Cscript%3Ewindow.__pwned%3D1%3C%2Fscript%3E',
  'r=NaN',
  'f=1e999',
  'size=99999999',
  '__proto__%5Bpolluted%5D=1',
  'constructor=1',
  'nl=%22%3E%3Cimg%20src%3Dx%20onerror%3Dwindow.__pwned%3D1%3E',
  'model=error&model=re',
  'theme=javascript:alert(1)',
].join('&');

describe('embed.html', () => {
  it('shows a visible note for garbled parameters and still becomes ready, with no console errors', async ({
    page,
  }) => {
    await openFigure(page, inject('baseUrl'), 'fig=table1&le=abc&r=1e9&__proto__=x&nl=<script>');
    const note = await page.textContent('.figure-note');
    expect(note).toContain('le="abc" is not a number');
    expect(note).toContain('r=1e9 is outside');
    expect(note).toContain('unknown parameter "__proto__"');
  });

  for (const fig of ['sphere', 'surface', 'table3']) {
    it(`fig=${fig}: hostile parameters change nothing but the figure's parameters`, async ({ page }) => {
      let dialogs = 0;
      page.on('dialog', (d) => {
        dialogs++;
        void d.dismiss();
      });
      await openFigure(page, inject('baseUrl'), `fig=${fig}&${HOSTILE}`);
      const report = await page.evaluate(() => ({
        pwned: (window as unknown as { __pwned?: number }).__pwned,
        polluted: ({} as Record<string, unknown>).polluted,
        scripts: [...document.scripts].map((s) => s.src.replace(location.origin, '')),
        imgs: document.querySelectorAll('img').length,
        theme: document.documentElement.dataset.theme,
        note: document.querySelector('.figure-note')?.textContent ?? '',
        label: document.querySelector('[role="figure"]')?.getAttribute('aria-label') ?? '',
      }));
      expect(report.pwned).toBeUndefined();
      expect(report.polluted).toBeUndefined();
      expect(report.scripts.every((s) => s.startsWith('/assets/'))).toBe(true);
      expect(report.imgs).toBe(0);
      expect(report.theme).toBe('auto');
      expect(report.note).toMatch(/le=".*" is not a number/);
      expect(report.note).toMatch(/r="NaN" is not a number/);
      expect(report.note).toMatch(/size=.* is outside/);
      expect(report.note).toMatch(/f=1e999 is outside 0–16: using 16/);
      expect(report.note).toMatch(/unknown parameter "__proto__\[polluted\]"/);
      if (fig !== 'table3')
        expect(report.label).toMatch(
          /\[L,E\] 90°, r \(R\.E exponent\) 10, f \(n = f·r\) 16, N·L ≤ 0 cut-off off/,
        );
      expect(dialogs).toBe(0);
    });
  }
});

describe('fig=identity in a docs author’s frame', () => {
  it.for([
    [640, 400],
    [360, 600],
    [900, 560],
  ] as const)(
    'fits a %i × %i frame: the sphere, its controls and every row of the terms lie inside it',
    async ([w, h], { page }) => {
      await page.setViewportSize({ width: w, height: h });
      await openFigure(page, inject('baseUrl'), 'fig=identity');
      const boxes = await page.evaluate(() => {
        const box = (el: Element | null) => {
          const r = el?.getBoundingClientRect();
          return r ? { top: r.top, bottom: r.bottom, left: r.left, right: r.right } : null;
        };
        return {
          sphere: box(document.querySelector('.identity-sphere .sphere')),
          reset: box(document.querySelector('.identity-reset')),
          rows: [...document.querySelectorAll('.identity-terms tr')].map(box),
        };
      });
      expect(boxes.rows.length).toBeGreaterThanOrEqual(12);
      for (const b of [boxes.sphere, boxes.reset, ...boxes.rows]) {
        expect(b).not.toBeNull();
        expect(b?.top).toBeGreaterThanOrEqual(-0.5);
        expect(b?.left).toBeGreaterThanOrEqual(-0.5);
        expect(b?.bottom).toBeLessThanOrEqual(h + 0.5);
        expect(b?.right).toBeLessThanOrEqual(w + 0.5);
      }
    },
  );
});

describe('every figure in a docs author’s frame', () => {
  /** How the figure's body fits the frame: overflow in px, and whether it is scrollable by keyboard. */
  const fit = (page: import('playwright-core').Page) =>
    page.evaluate(() => {
      const body = document.querySelector<HTMLElement>('.figure-body') as HTMLElement;
      const doc = document.documentElement;
      return {
        over: Math.max(body.scrollHeight - body.clientHeight, body.scrollWidth - body.clientWidth),
        docOver: doc.scrollHeight - doc.clientHeight,
        overflowY: getComputedStyle(body).overflowY,
        tabIndex: body.tabIndex,
      };
    });

  it.for(FIGURE_NAMES)(
    'fig=%s fills the frame of its snippet without scrolling, and in a small one scrolls rather than hide',
    async (fig, { page }) => {
      await page.setViewportSize(figureRow(fig).frame);
      await openFigure(page, inject('baseUrl'), `fig=${fig}`);
      await page.waitForTimeout(200);
      // Plotly's toolbar keeps zoom, reset and download only: no share button (it needs a chart server).
      const tools = await page
        .locator('.modebar-btn')
        .evaluateAll((els) => els.map((e) => e.getAttribute('data-title')));
      expect(tools.filter((t) => /share|lasso|select/i.test(t ?? ''))).toEqual([]);
      const big = await fit(page);
      expect(big.over, 'overflow in the snippet’s frame').toBeLessThanOrEqual(1);
      expect(big.docOver).toBeLessThanOrEqual(0);
      // A small frame: figures that scale still fit; the others scroll, and the keyboard can scroll them.
      // (Polled: a figure that lays itself out again for the new width settles within a few frames.)
      await page.setViewportSize({ width: 360, height: 320 });
      await expect
        .poll(
          async () => {
            const small = await fit(page);
            return (
              small.docOver <= 0 && (small.over <= 1 || (small.overflowY === 'auto' && small.tabIndex === 0))
            );
          },
          { timeout: 15_000 },
        )
        .toBe(true);
    },
  );
});
