/**
 * Dragging a control on the article: Figure 5's surface is held back while r is dragged, marked as
 * updating (aria-busy="true" and a role="status" line), and once the control settles its drawing is
 * exactly a fresh load's at the final value.
 */
import type { Page } from 'playwright-core';
import { expect, inject } from 'vitest';
import { it } from '../support/page.ts';

/** The z rows of Figure 5's surface trace, as Plotly holds them. */
function surfaceZ(page: Page): Promise<number[][]> {
  return page.evaluate(() => {
    const gd = document.querySelector('.figure5 .js-plotly-plot') as unknown as {
      data: { type: string; z: number[][] }[];
    };
    const t = gd.data.find((d) => d.type === 'surface');
    if (!t) throw new Error('no surface trace');
    return t.z.map((row) => Array.from(row));
  });
}

it('Figure 5 after a drag of r is marked as updating meanwhile, then equals a fresh load at the final r', async ({
  page,
}) => {
  const base = inject('baseUrl');
  await page.goto(new URL('index.html', base).href);
  await page.locator('[data-figure="surface"]').scrollIntoViewIfNeeded();
  await page.waitForSelector('[data-figure="surface"][data-ready="true"]', { timeout: 90_000 });
  const drag = await page.evaluate(async () => {
    const slider = document.querySelector<HTMLInputElement>('#controls input[type=range][id^="ctl-r-"]');
    const fig = document.querySelector<HTMLElement>('[data-figure="surface"] .figure5');
    if (!slider || !fig) throw new Error('no r slider or no Figure 5');
    const marks: { busy: string | null; status: string }[] = [];
    const watch = new MutationObserver(() =>
      marks.push({
        busy: fig.getAttribute('aria-busy'),
        status: fig.querySelector('.figure-updating[role="status"]')?.textContent ?? '',
      }),
    );
    watch.observe(fig, { attributes: true, attributeFilter: ['aria-busy'] });
    // The slider is logarithmic (ui/log-scale.ts): its value is a position; the number box shows r.
    const box = document.querySelector<HTMLInputElement>('#controls [data-param="r"] input[type=number]');
    if (!box) throw new Error('no r number box');
    let pos = Number(slider.value);
    // Every draw's r, from the start of the drag: on a loaded machine a pause between two inputs can pass
    // for a settled control and draw an intermediate r, which may already be the final one (two slider
    // positions can round to the same r, and then no further draw comes).
    let drawnR: number | null = null;
    fig.addEventListener('figure-drawn', (e) => {
      drawnR = (e as CustomEvent<{ r: number }>).detail.r;
    });
    const settled = async (final: number) => {
      const until = performance.now() + 120_000;
      while (!(drawnR === final && fig.getAttribute('aria-busy') === null)) {
        if (performance.now() > until)
          throw new Error(`Figure 5 never drew r = ${final} (last drawn ${drawnR})`);
        await new Promise((res) => setTimeout(res, 50));
      }
    };
    // A drag starts with the pointer going down on the slider and ends with its release.
    slider.dispatchEvent(new PointerEvent('pointerdown', { bubbles: true }));
    for (let k = 0; k < 40; k++) {
      pos += 2;
      slider.value = String(pos);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      // Two inputs a frame, as a quick drag gives: the second always finds the first's draw under way,
      // however late a loaded machine runs the timer, so the runner knows it for a drag.
      if (k % 2 === 1 && k < 39) await new Promise((res) => setTimeout(res, 16));
    }
    slider.dispatchEvent(new PointerEvent('pointerup', { bubbles: true }));
    // Figure 5 waits for the control to settle, so the final draw comes after this.
    const r = Number(box.value);
    // Let the control settle (150 ms without input) before looking for the final draw.
    await new Promise((res) => setTimeout(res, 300));
    await settled(r);
    // The mark comes off when the runner finishes the draw, just after its figure-drawn event.
    await new Promise((res) => setTimeout(res, 50));
    watch.disconnect();
    return {
      r,
      marks,
      busyAfter: fig.getAttribute('aria-busy'),
      noteAfter: fig.querySelectorAll('.figure-updating').length,
    };
  });
  // Marked while held back, with a short status text; unmarked once drawn.
  const on = drag.marks.find((m) => m.busy === 'true');
  expect(on?.status).toMatch(/updating/i);
  expect(drag.marks.at(-1)?.busy).toBeNull();
  expect(drag.busyAfter).toBeNull();
  expect(drag.noteAfter).toBe(0);
  expect(drag.r).toBeGreaterThan(10);
  const dragged = await surfaceZ(page);

  await page.goto(new URL(`embed.html?fig=surface&r=${drag.r}`, base).href);
  await page.waitForSelector('#figure[data-ready="true"]', { timeout: 90_000 });
  const fresh = await surfaceZ(page);
  expect(dragged).toHaveLength(181);
  expect(dragged).toEqual(fresh);
}, 300_000);
