/**
 * <renh-figure> on a docs page of another origin, loading renh-figure.js alone under a policy that allows
 * no inline script: it renders the embed page beside its script at the figure's aspect ratio (or height=),
 * re-renders on an attribute change, dispatches ready/error, and turns hostile attributes into a note.
 */
import { describe, expect, inject, it } from 'vitest';
import { FRAMES } from '../../src/figures/frames.ts';
import { collectErrors, useBrowser } from '../browser/browser.ts';
import { useDocsServer } from './docs-page.ts';

const browser = useBrowser();
const docs = useDocsServer(() => inject('baseUrl'));

/** Records each element's ready/error events (by element id) on the docs page, before its scripts run. */
const RECORD = `(${(() => {
  const log: { id: string; type: string; detail: unknown }[] = [];
  (window as unknown as { __events: typeof log }).__events = log;
  for (const type of ['ready', 'error'])
    addEventListener(
      type,
      (e) => {
        const t = e.target as HTMLElement;
        if (t.localName === 'renh-figure') log.push({ id: t.id, type, detail: (e as CustomEvent).detail });
      },
      true,
    );
}).toString()})()`;

type Ev = {
  id: string;
  type: string;
  detail: { fig: string; params?: Record<string, unknown>; message?: string };
};

async function events(page: import('playwright-core').Page, done: (e: Ev[]) => boolean): Promise<Ev[]> {
  for (let k = 0; k < 240; k++) {
    const ev = await page.evaluate(() => (window as unknown as { __events: Ev[] }).__events);
    if (done(ev)) return ev;
    await page.waitForTimeout(250);
  }
  return page.evaluate(() => (window as unknown as { __events: Ev[] }).__events);
}

describe('<renh-figure>', () => {
  it('renders, sizes, re-renders and reports from a cross-origin docs page', async () => {
    const base = inject('baseUrl');
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    await page.addInitScript(RECORD);
    const script = new URL('renh-figure.js', base).href;
    const url = docs().serve(
      'p1.html',
      `<script type="module" src="${script}"></script><main>` +
        `<renh-figure id="a" fig="surface" le="120" r="20"></renh-figure>` +
        `<renh-figure id="b" fig="sphere" height="200" data-x="1" title="t"></renh-figure>` +
        `<renh-figure id="c" fig="nope"></renh-figure></main>`,
    );
    await page.goto(url);
    const ev = await events(page, (e) => e.filter((x) => x.type === 'ready').length >= 3);
    const ready = (id: string) => ev.filter((e) => e.id === id && e.type === 'ready').map((e) => e.detail);
    expect(ready('a')[0]?.params).toMatchObject({ le: 120, r: 20 });
    expect(ready('b')[0]?.fig).toBe('sphere');
    expect(ev.find((e) => e.id === 'c' && e.type === 'error')?.detail.message).toContain(
      'Unknown figure "nope"',
    );
    const boxes = await page.evaluate(() =>
      ['a', 'b'].map((id) => {
        const frame = document.getElementById(id)!.shadowRoot!.querySelector('iframe')!;
        const r = frame.getBoundingClientRect();
        return { w: r.width, h: r.height, src: frame.src };
      }),
    );
    const surface = FRAMES.surface.frame;
    expect(boxes[0]!.w).toBe(600);
    expect(Math.abs(boxes[0]!.h - (600 * surface.height) / surface.width)).toBeLessThan(1.5);
    expect(boxes[1]!.h).toBe(200);
    expect(new URL(boxes[0]!.src).pathname).toBe(new URL('embed.html', base).pathname);
    // Only the parameter table's keys are forwarded.
    expect(new URL(boxes[1]!.src).search).toBe('?fig=sphere');
    // An attribute change re-renders the figure.
    await page.evaluate(() => document.getElementById('a')!.setAttribute('le', '30'));
    const again = await events(page, (e) => e.filter((x) => x.id === 'a' && x.type === 'ready').length >= 2);
    expect(again.filter((e) => e.id === 'a' && e.type === 'ready')[1]?.detail.params).toMatchObject({
      le: 30,
    });
    expect(errors).toEqual([]);
    await page.close();
  });

  it('turns hostile attribute values into a note: nothing injected, the prototype untouched', async () => {
    const base = inject('baseUrl');
    const page = await browser().context.newPage();
    const errors = collectErrors(page);
    let dialogs = 0;
    page.on('dialog', (d) => {
      dialogs++;
      void d.dismiss();
    });
    await page.addInitScript(RECORD);
    const script = new URL('renh-figure.js', base).href;
    const url = docs().serve(
      'p2.html',
      `<script type="module" src="${script}"></script><main id="m"></main>`,
    );
    await page.goto(url);
    await page.waitForFunction(() => customElements.get('renh-figure') !== undefined);
    const hostile = [
      '<script>window.__pwned=1</script>',
      '__proto__',
      'NaN',
      '1e308',
      'x'.repeat(100_000),
      '"><img src=x onerror="window.__pwned=1">',
    ];
    const keys = ['fig', 'le', 'r', 'f', 'nl', 'theme', 'pad', 'size', 'height'];
    await page.evaluate(
      ({ hostile, keys }) => {
        hostile.forEach((v, k) => {
          const el = document.createElement('renh-figure');
          el.id = `h${k}`;
          for (const key of keys) el.setAttribute(key, v);
          document.getElementById('m')!.append(el);
        });
      },
      { hostile, keys },
    );
    const ev = await events(page, (e) => e.filter((x) => x.type === 'ready').length >= hostile.length);
    expect(ev.filter((e) => e.type === 'ready').length).toBe(hostile.length);
    const report = await page.evaluate(() => ({
      pwned: (window as unknown as { __pwned?: number }).__pwned,
      protoKeys: Object.getOwnPropertyNames(Object.prototype).length,
      polluted: ({} as Record<string, unknown>).polluted,
      imgs: document.querySelectorAll('img').length,
      notes: [...document.querySelectorAll('renh-figure')].map((el) => {
        const p = el.shadowRoot!.querySelector('p')!;
        return { text: p.textContent ?? '', hidden: p.hidden, children: p.children.length };
      }),
      srcLengths: [...document.querySelectorAll('renh-figure')].map(
        (el) => el.shadowRoot!.querySelector('iframe')!.src.length,
      ),
    }));
    expect(report.pwned).toBeUndefined();
    expect(report.polluted).toBeUndefined();
    expect(report.protoKeys).toBe(
      await page.evaluate(() => Object.getOwnPropertyNames(Object.getPrototypeOf({})).length),
    );
    expect(report.imgs).toBe(0);
    for (const n of report.notes) {
      expect(n.hidden).toBe(false);
      expect(n.children).toBe(0);
      expect(n.text.length).toBeGreaterThan(0);
    }
    expect(Math.max(...report.srcLengths)).toBeLessThan(2000);
    expect(dialogs).toBe(0);
    expect(errors).toEqual([]);
    await page.close();
  });
});
