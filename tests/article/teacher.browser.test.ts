/**
 * The article as a teacher uses it in class: from the first paint (the HTML alone, before any script), a
 * skimming reader never sees a figure's place without its title and a status, one Tab pass reaches every figure's controls in reading order, the controls work on
 * the scale of their quantity, Reset and Copy link do what they say, wide equations scroll on a phone with
 * their number in view, and the figures carry the paper's numbers.
 */
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { it } from '../support/page.ts';

/** Polls wait this long: the machines are shared and software WebGL is slow under load. */
const POLL = { timeout: 30_000 };

const article = (query = '') => new URL(`index.html${query}`, inject('baseUrl')).href;

/** What the keyboard can focus inside a figure (the article's own list, src/ui/mount.ts). */
const FOCUSABLE =
  'a[href], button:not([disabled]), input:not([disabled]), select:not([disabled]), textarea:not([disabled]), [tabindex]:not([tabindex="-1"])';

/**
 * The figures on screen now: each one's name, whether it is drawn, and, if not, whether its place shows its
 * title, a non-empty role="status" line and aria-busy="true".
 */
function onScreen(page: Page) {
  return page.evaluate(() =>
    [...document.querySelectorAll<HTMLElement>('[data-figure]')]
      .filter((el) => {
        const r = el.getBoundingClientRect();
        return r.bottom > 0 && r.top < innerHeight && r.height > 0;
      })
      .map((el) => {
        const box = el.querySelector<HTMLElement>('.figure-placeholder');
        const title = box?.querySelector('.figure-placeholder-title')?.textContent ?? '';
        const status = box?.querySelector('[role="status"]')?.textContent ?? '';
        return {
          name: el.dataset.figure ?? '?',
          drawn: el.dataset.ready === 'true',
          placeholder: box !== null && title.length > 10 && status.length > 5 && el.ariaBusy === 'true',
          height: el.getBoundingClientRect().height,
        };
      }),
  );
}

describe('a teacher reading the article', () => {
  it('sees every figure place with its title, a status and its room, every equation numbered and an ellipsis for each number to come, at first paint, before any script runs', async ({
    page,
  }) => {
    // What the first paint shows is the HTML and CSS alone: the page's module script is held back.
    await page.route('**/index.html*', async (route) => {
      const response = await route.fetch();
      const body = (await response.text()).replace(/<script type="module"[^>]*><\/script>/g, '');
      await route.fulfill({ response, body });
    });
    for (const width of [1280, 375]) {
      await page.setViewportSize({ width, height: 800 });
      await page.goto(article());
      expect(await page.locator('script[type="module"]').count()).toBe(0);
      // A number of the prose not filled in yet shows an ellipsis, not a gap in the sentence.
      const gaps = await page.evaluate(() =>
        [...document.querySelectorAll<HTMLElement>('output[data-live], .scrub')]
          .filter((el) => el.textContent === '' && getComputedStyle(el, '::before').content !== '"…"')
          .map((el) => el.outerHTML),
      );
      expect(gaps).toEqual([]);
      expect(await page.locator('output[data-live]').count()).toBeGreaterThan(10);
      // The equations too are in their rows with their numbers: nothing moves when the script runs.
      expect(
        await page.locator('.equation > .katex-display + .equation-number').count(),
      ).toBeGreaterThanOrEqual(18);
      // Each place measured in view, as the reader meets it: a section away from the viewport is not laid
      // out yet (content-visibility, styles.css).
      const places = await page.evaluate(async () => {
        const frame = () => new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
        const measured = [];
        for (const el of document.querySelectorAll<HTMLElement>('[data-figure]')) {
          el.scrollIntoView({ block: 'center' });
          await frame();
          const style = getComputedStyle(el);
          const reserve = parseFloat(
            style.getPropertyValue(innerWidth < 700 ? '--reserve-phone' : '--reserve'),
          );
          const aspect = parseFloat(style.getPropertyValue('--reserve-aspect'));
          const box = el.getBoundingClientRect();
          measured.push({
            name: el.dataset.figure ?? '?',
            title: el.querySelector('.figure-placeholder-title')?.textContent ?? '',
            status: el.querySelector('.figure-placeholder [role="status"]')?.textContent ?? '',
            busy: el.ariaBusy,
            label: el.ariaLabel,
            height: box.height,
            room: aspect > 0 ? box.width / aspect : reserve,
          });
        }
        return measured;
      });
      expect(places.length).toBeGreaterThanOrEqual(15);
      for (const p of places) {
        expect(p.title.length, p.name).toBeGreaterThan(10);
        expect(p.label, p.name).toBe(p.title);
        expect(p.status, p.name).toMatch(/^(drawing|computing) .+…$/);
        expect(p.busy, p.name).toBe('true');
        expect(p.room, p.name).toBeGreaterThan(100);
        expect(p.height, p.name).toBeGreaterThanOrEqual(p.room - 1);
      }
    }
  });

  it('skimming a screen every 0.5 s from a fresh load, never sees a figure place without its title and a status', async ({
    page,
  }) => {
    await page.goto(article());
    const seen = new Set<string>();
    for (let k = 0; k < 400; k++) {
      for (const f of await onScreen(page)) {
        seen.add(f.name);
        expect(f.drawn || f.placeholder, `${f.name} on screen, neither drawn nor holding its place`).toBe(
          true,
        );
        expect(f.height).toBeGreaterThan(100);
      }
      const end = await page.evaluate(() => {
        const done = scrollY + innerHeight >= document.documentElement.scrollHeight - 2;
        scrollBy(0, innerHeight);
        return done;
      });
      if (end) break;
      await page.waitForTimeout(500);
    }
    expect(seen.size).toBe(await page.locator('[data-figure]').count());
  });

  it('reaches every control of every figure in one Tab pass, in reading order', async ({ page }) => {
    await page.goto(article());
    const visited: string[] = [];
    for (let k = 0; k < 1500; k++) {
      await page.keyboard.press('Tab');
      // Focus on a waiting figure's place: it mounts and hands focus to its first control.
      await page.waitForFunction(() => {
        const a = document.activeElement as HTMLElement | null;
        return !(a?.matches('[data-figure]') && a.dataset.ready !== 'true');
      });
      const at = await page.evaluate((sel) => {
        const a = document.activeElement as HTMLElement | null;
        if (!a || a === document.body) return null;
        const fig = a.closest<HTMLElement>('[data-figure]');
        if (!fig || a === fig) return a.id || a.tagName;
        return `${fig.dataset.figure}:${[...fig.querySelectorAll(sel)].indexOf(a)}`;
      }, FOCUSABLE);
      // Past the last control, focus leaves the page (the body) or wraps round to the first one.
      if (at === null || (visited.length > 0 && at === visited[0])) break;
      visited.push(at);
    }
    // Everything is mounted now: every figure's controls the keyboard can reach, in document order.
    const expected = await page.evaluate((sel) => {
      const shown = (el: HTMLElement) => el.getClientRects().length > 0 && !el.closest('[hidden], [inert]');
      return [...document.querySelectorAll<HTMLElement>('[data-figure]')].flatMap((fig) =>
        [...fig.querySelectorAll<HTMLElement>(sel)]
          .map((el, k) => ({ el, k }))
          .filter(({ el }) => shown(el) && el.tabIndex >= 0)
          .map(({ k }) => `${fig.dataset.figure}:${k}`),
      );
    }, FOCUSABLE);
    expect(expected.length).toBeGreaterThan(20);
    expect(visited.filter((v) => expected.includes(v))).toEqual(expected);
  });

  it('moves r on a logarithmic slider in nice steps, with the number box exact and the URL unchanged in meaning', async ({
    page,
  }) => {
    await page.goto(article());
    const slider = page.locator('#controls [data-param="r"] input[type=range]');
    const box = page.getByRole('spinbutton', { name: 'r (R.E exponent) value' });
    const r = () => box.inputValue();
    await slider.focus();
    const steps: [string, string][] = [
      ['ArrowUp', '20'],
      ['PageUp', '200'],
      ['ArrowDown', '100'],
      ['PageDown', '10'],
      ['ArrowLeft', '5'],
    ];
    for (const [key, want] of steps) {
      await page.keyboard.press(key);
      await expect.poll(r, POLL).toBe(want);
      expect(await slider.getAttribute('aria-valuetext')).toBe(want);
    }
    // r = 10 (the default) sits a third of the way along, not at the far left.
    await box.fill('10');
    await expect.poll(async () => Number(await slider.inputValue()), POLL).toBeGreaterThan(300);
    await box.fill('12.3');
    await expect.poll(() => new URL(page.url()).searchParams.get('r'), POLL).toBe('12.3');
    expect(await slider.getAttribute('aria-valuetext')).toBe('12.3');
  });

  it('disables a distance only while no figure uses it, says why, and names the options in words', async ({
    page,
  }) => {
    await page.goto(article());
    // The eye is at infinity, but the distance figure on the page reads the eye distance anyway.
    const eyeDist = page.locator('#controls [data-param="eyeDist"]');
    expect(await page.locator('[data-figure="distance"]').count()).toBe(1);
    expect(await eyeDist.locator('input[type=range]').isDisabled()).toBe(false);
    expect(await eyeDist.locator('label').textContent()).toBe('eye distance');
    const eye = page.locator('#controls [data-param="eye"] select');
    expect(await eye.locator('option').allTextContents()).toEqual(['at infinity', 'at a distance']);
    // The light distance is read by no figure while the light is directional.
    const lightDist = page.locator('#controls [data-param="lightDist"]');
    expect(await lightDist.locator('input[type=number]').isDisabled()).toBe(true);
    expect(await lightDist.locator('label').textContent()).toMatch(/not used: the light is directional/);
    const light = page.locator('#controls [data-param="light"] select');
    expect(await light.locator('option').allTextContents()).toEqual([
      'directional, at infinity',
      'a point at a distance',
    ]);
    await light.selectOption('point');
    await expect.poll(() => lightDist.locator('input[type=number]').isDisabled(), POLL).toBe(false);
    expect(await lightDist.locator('label').textContent()).toBe('light distance');
    expect(new URL(page.url()).searchParams.get('light')).toBe('point');
  });

  it('copies the link of exactly what is shown, and Reset puts every setting back', async ({ page }) => {
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.goto(article('?le=135&r=40'));
    await page.getByRole('spinbutton', { name: 'f (n = f·r) value' }).fill('2');
    await expect.poll(() => new URL(page.url()).searchParams.get('f'), POLL).toBe('2');
    await page.getByRole('button', { name: 'Copy link' }).click();
    await expect.poll(() => page.locator('.settings-status').textContent(), POLL).toMatch(/Link copied/);
    const copied = new URL(await page.evaluate(() => navigator.clipboard.readText()));
    expect(Object.fromEntries(copied.searchParams)).toEqual({ le: '135', r: '40', f: '2' });
    await page.getByRole('button', { name: 'Reset all' }).click();
    await expect.poll(() => new URL(page.url()).search, POLL).toBe('');
    expect(await page.getByRole('spinbutton', { name: '[L,E] value' }).inputValue()).toBe('90');
  });

  it('on a 375 px phone, a wide equation scrolls, fades where cut, is a labelled tab stop, and keeps its number in view', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 375, height: 800 });
    await page.goto(article());
    // Each row read in view, as the reader scrolls past it: a box is marked once its section is laid out
    // (content-visibility, styles.css).
    const read = () =>
      page.evaluate(async () => {
        const rows = [];
        for (const row of document.querySelectorAll<HTMLElement>('.equation')) {
          row.scrollIntoView({ block: 'center' });
          await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
          const box = row.querySelector<HTMLElement>('.katex-display') as HTMLElement;
          const num = row.querySelector<HTMLElement>('.equation-number');
          rows.push({
            wide: box.scrollWidth > box.clientWidth + 1,
            tab: box.tabIndex,
            label: box.getAttribute('aria-label') ?? '',
            cut: box.dataset.cut ?? '',
            number: num?.textContent ?? '',
            numberRight: num ? num.getBoundingClientRect().right : 0,
          });
        }
        return rows;
      });
    // The boxes are marked a frame after start-up, which on a loaded machine may be seconds after load.
    await expect
      .poll(async () => (await read()).filter((e) => e.wide && e.tab === 0 && e.cut).length, {
        timeout: 30_000,
      })
      .toBeGreaterThanOrEqual(4);
    const eqs = await read();
    const wide = eqs.filter((e) => e.wide);
    expect(wide.length).toBeGreaterThanOrEqual(4);
    for (const e of wide) {
      expect(e.tab).toBe(0);
      expect(e.cut).toBe('right');
      expect(e.label).toContain(e.number ? `Equation ${e.number}` : 'Equation');
    }
    for (const e of eqs.filter((x) => x.number)) expect(e.numberRight).toBeLessThanOrEqual(375);
    expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(375);
  });

  it('numbers figures and equations as the paper does, and letters its own equations', async ({ page }) => {
    await page.goto(article());
    const tags = await page.locator('.equation-number').allTextContents();
    const numbers = tags.filter((t) => /^\(\d+\)$/.test(t)).map((t) => Number(t.slice(1, -1)));
    expect(numbers).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]);
    const letters = tags.filter((t) => /^\([A-Z]\)$/.test(t));
    expect(letters).toEqual(['(A)', '(B)', '(C)', '(D)', '(E)']);
    for (const [name, n] of [
      ['grid', 2],
      ['quadrics', 3],
    ] as const) {
      const fig = page.locator(`[data-figure="${name}"]`);
      await fig.scrollIntoViewIfNeeded();
      await fig.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 60_000 });
      expect(await fig.locator('.figure-caption').textContent()).toMatch(new RegExp(`^Figure ${n}\\. `));
    }
  });

  it('marks a slow redraw busy only with a status line, and clears every mark once drawn', async ({
    page,
  }) => {
    await page.goto(article());
    const fig = page.locator('[data-figure="surface"]');
    await fig.scrollIntoViewIfNeeded();
    await fig.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 60_000 });
    await page.evaluate(() => {
      const w = window as unknown as { marks: string[] };
      w.marks = [];
      new MutationObserver((list) => {
        for (const m of list)
          for (const n of m.addedNodes)
            if (n instanceof HTMLElement && n.classList.contains('figure-busy'))
              w.marks.push(`${n.getAttribute('role')}|${n.textContent}`);
      }).observe(document.body, { childList: true, subtree: true });
    });
    await page.getByRole('spinbutton', { name: '[L,E] value' }).fill('150');
    await expect
      .poll(() => page.locator('[data-figure][data-ready][aria-busy="true"], .figure-busy').count(), {
        timeout: 30_000,
      })
      .toBe(0);
    const marks = await page.evaluate(() => (window as unknown as { marks: string[] }).marks);
    for (const m of marks) expect(m).toMatch(/^status\|re(drawing|computing) /);
  });
});
