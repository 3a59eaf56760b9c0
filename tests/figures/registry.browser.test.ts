/**
 * Every registry row, held to what it says: the figure mounts in embed.html (ready, no console error),
 * follows exactly the parameters its row lists (each listed one changes the drawing or its visible text;
 * all the others together change nothing, pixels and text alternative), and the article's embedding
 * guide shows the row's title, frame and parameters.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject, it } from 'vitest';
import { FIGURE_NAMES, FRAME_PARAMS, figureRow } from '../../src/figures/registry.ts';
import { PARAMS, urlKey, type ParamName } from '../../src/state/params.ts';
import { collectErrors, openFigure, useBrowser } from '../browser/browser.ts';

const browser = useBrowser();

/** A value other than the default for each parameter a figure may follow. */
const CHANGED: Partial<Record<ParamName, string>> = {
  le: '45',
  r: '20',
  f: '2',
  cutoff: '1',
  eye: 'near',
  eyeDist: '3',
  az: '60',
  light: 'point',
  lightDist: '3',
  model: 'nh',
  lobe: 'normalized',
  size: '200',
  outline: '1',
  view: 'heatmap',
};
/**
 * Settings under which every other one matters: an eye distance needs a near eye, a light distance a point
 * light, f a model that uses N.H, and the cut-off an [L,E] at which normals facing away from the light err.
 */
const CONTEXT: Partial<Record<ParamName, string>> = {
  eye: 'near',
  light: 'point',
  model: 'error',
  le: '150',
};
/** The parameters any figure may follow: all but fig and the frame's (theme, pad), which every figure takes. */
const FOLLOWABLE = (Object.keys(PARAMS) as ParamName[]).filter(
  (n) => n !== 'fig' && !FRAME_PARAMS.includes(n),
);

it('gives every followable parameter a changed value', () => {
  expect(FOLLOWABLE.filter((n) => CHANGED[n] === undefined)).toEqual([]);
});

/** The query for figure `fig` with `settings` (by parameter name, written with their URL keys). */
function query(fig: string, settings: Partial<Record<ParamName, string>>): string {
  const q = new URLSearchParams({ fig });
  for (const [name, v] of Object.entries(settings)) q.set(urlKey(name as ParamName), v);
  return q.toString();
}

/** What a figure shows for a query: its pixels, its visible text and its text alternative. */
async function shown(page: Page, q: string): Promise<{ png: string; text: string; label: string }> {
  await openFigure(page, inject('baseUrl'), q);
  // Plotly's WebGL scenes and the paced redraws land after a frame or two.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.waitForTimeout(300);
  const root = page.locator('#figure');
  // A figure that fits itself to the frame may lay out once more after its first frame: the picture is the
  // one that two screenshots in a row agree on.
  let png = (await root.screenshot()).toString('base64');
  for (let k = 0; k < 5; k++) {
    await page.waitForTimeout(200);
    const again = (await root.screenshot()).toString('base64');
    if (again === png) break;
    png = again;
  }
  return {
    png,
    text: (await root.innerText()).replace(/\s+/g, ' '),
    label: (await root.locator('[role="figure"]').first().getAttribute('aria-label')) ?? '',
  };
}

/** Levels a channel may differ by, and the share of pixels that may differ at all, in the same picture. */
const RASTER_NOISE = { levels: 8, share: 0.001 };

/**
 * Whether two screenshots show the same picture: the same size, and at most raster noise apart. A figure
 * scaled to its frame (fit.ts) lies in a layer that Chromium may rasterise at one scale or another from one
 * load to the next (two loads of the same query differ by a level or two on a few antialiased pixels, as
 * measured on the lab's slider); a parameter a figure follows changes far more. `blank` decodes them (a page
 * with no content security policy, unlike the embed page, which fetches no data: URL).
 */
async function samePicture(blank: Page, a: string, b: string): Promise<boolean> {
  if (a === b) return true;
  return blank.evaluate(
    async ([a, b, noise]) => {
      const decode = async (png: string) => {
        const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${png}`)).blob());
        const ctx = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
        ctx.drawImage(bitmap, 0, 0);
        return ctx.getImageData(0, 0, bitmap.width, bitmap.height);
      };
      const [pa, pb] = await Promise.all([decode(a), decode(b)]);
      if (pa.width !== pb.width || pa.height !== pb.height) return false;
      let differing = 0;
      for (let i = 0; i < pa.data.length; i += 4) {
        let d = 0;
        for (let c = 0; c < 4; c++) d = Math.max(d, Math.abs(pa.data[i + c]! - pb.data[i + c]!));
        if (d > noise.levels) return false;
        if (d > 0) differing++;
      }
      return differing <= noise.share * pa.width * pa.height;
    },
    [a, b, RASTER_NOISE] as const,
  );
}

describe('the figure registry', () => {
  it.each(FIGURE_NAMES)('fig=%s follows exactly the parameters its row lists', async (fig) => {
    const row = figureRow(fig);
    const page = await browser().context.newPage();
    await page.setViewportSize(row.frame);
    const errors = collectErrors(page);
    const blank = await browser().context.newPage();
    try {
      // One load per distinct query: the "before" of most parameters is the same context.
      const seen = new Map<string, Awaited<ReturnType<typeof shown>>>();
      const look = async (settings: Partial<Record<ParamName, string>>) => {
        const q = query(fig, settings);
        const got = seen.get(q) ?? (await shown(page, q));
        seen.set(q, got);
        return got;
      };
      const plain = await look({});
      expect(plain.label.startsWith(row.title)).toBe(true);
      // Every parameter the row does not list, changed at once: nothing changes.
      const others = Object.fromEntries(
        FOLLOWABLE.filter((n) => !row.follows.includes(n)).map((n) => [n, CHANGED[n]]),
      );
      const unlisted = await look(others);
      expect({ ...unlisted, png: '' }).toEqual({ ...plain, png: '' });
      expect(
        await samePicture(blank, unlisted.png, plain.png),
        `fig=${fig}: unlisted parameters change its pixels`,
      ).toBe(true);
      // Each parameter the row lists, changed alone (in a context where it matters): the drawing or its text changes.
      for (const name of row.follows) {
        const context = Object.fromEntries(Object.entries(CONTEXT).filter(([n]) => n !== name));
        const before = await look(context);
        const after = await look({ ...context, [name]: CHANGED[name] });
        const changed = after.text !== before.text || !(await samePicture(blank, after.png, before.png));
        expect(changed, `fig=${fig}: changing ${name} changes nothing`).toBe(true);
      }
      expect(errors).toEqual([]);
    } finally {
      await blank.close();
      await page.close();
    }
  });

  it("the article's embedding guide shows each row's title, frame and parameters", async () => {
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    try {
      await page.goto(new URL('index.html', inject('baseUrl')).href);
      await page.waitForSelector('#embed-docs details');
      const entries = await page.locator('#embed-docs details').evaluateAll((els) =>
        els.map((el) => ({
          summary: el.querySelector('summary')?.textContent ?? '',
          snippet: el.querySelector('pre code')?.textContent ?? '',
          params: [...el.querySelectorAll('tbody tr')].map((tr) => tr.querySelector('td')?.textContent ?? ''),
        })),
      );
      expect(entries.map((e) => e.summary)).toEqual(
        FIGURE_NAMES.map((f) => `fig=${f} — ${figureRow(f).title}`),
      );
      entries.forEach((e, k) => {
        const fig = FIGURE_NAMES[k] as (typeof FIGURE_NAMES)[number];
        const { frame, follows } = figureRow(fig);
        expect(e.snippet).toContain(`embed.html?fig=${fig}"`);
        expect(e.snippet).toContain(`width="${frame.width}" height="${frame.height}"`);
        expect(e.params).toEqual([...follows, ...FRAME_PARAMS].map(urlKey));
      });
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
