/**
 * The article's HTML as the build writes it: every figure's place holds its placeholder (title, status,
 * aria-busy, reserved room) before any script runs, from the same data the page's script uses.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { FIGURE_NAMES } from '../../src/figures/names.ts';
import { placeholderMarkup } from '../../src/figures/places.ts';
import { articleHtml } from '../../vite-plugins/article-html.ts';
import { equationRow } from '../../vite-plugins/equation-rows.ts';
import { writePlaceholders } from '../../vite-plugins/figure-places.ts';

/** index.html through the article plugin's transform, as `vite build` and `vite` serve it. */
function builtArticle(): string {
  const plugin = articleHtml()[0];
  const hook = plugin?.transformIndexHtml;
  if (!hook || typeof hook === 'function') throw new Error('the article plugin has no ordered transform');
  const html = readFileSync(join(import.meta.dirname, '..', '..', 'index.html'), 'utf8');
  return (hook.handler as (html: string) => string)(html);
}

/** `text` with the entities writePlaceholders writes decoded. */
const decode = (text: string) =>
  text.replace(/&#(\d+);/g, (_, code: string) => String.fromCharCode(Number(code))).replace(/&quot;/g, '"');

/**
 * The [data-figure] places of `html` (an opening tag and, up to its closing, the place's content), each
 * with its attributes and the text of its placeholder's title and status lines.
 */
function places(html: string) {
  const tag = /<div\b([^>]*\sdata-figure="[^"]*"[^>]*)>((?:(?!<div\b[^>]*data-figure=)[\s\S])*?<\/div>)?/g;
  return [...html.matchAll(tag)].map(([, attrs = '', inner = '']) => {
    const a = new Map(
      [...attrs.matchAll(/\s([\w-]+)="([^"]*)"/g)].map(([, k = '', v = '']) => [k, decode(v)]),
    );
    const line = (cls: string) =>
      decode(new RegExp(`<p class="${cls}"[^>]*>([^<]*)</p>`).exec(inner)?.[1] ?? '');
    return {
      name: a.get('data-figure') ?? '',
      role: a.get('role'),
      label: a.get('aria-label'),
      busy: a.get('aria-busy'),
      style: a.get('style') ?? '',
      className: a.get('class') ?? '',
      title: line('figure-placeholder-title'),
      status: /role="status"/.test(inner) ? line('figure-placeholder-status') : '',
    };
  });
}

describe('the article plugin writes every placeholder into the HTML', () => {
  it('gives every figure place in index.html its title, status, aria-busy and reserved room', () => {
    const found = places(builtArticle());
    expect(found.length).toBeGreaterThanOrEqual(15);
    for (const p of found) {
      expect(FIGURE_NAMES).toContain(p.name);
      const m = placeholderMarkup(p.name as (typeof FIGURE_NAMES)[number]);
      expect(p, p.name).toMatchObject({
        role: 'figure',
        label: m.title,
        busy: 'true',
        title: m.title,
        status: m.status,
      });
      expect(p.className).toMatch(/\bfigure\b/);
      for (const [key, value] of Object.entries(m.style)) expect(p.style).toContain(`${key}: ${value}`);
    }
  });

  it('escapes what it writes and keeps the place’s own attributes', () => {
    const out = writePlaceholders(
      '<div id="x" class="figure figure-wide" data-figure="surface" data-k="1"></div>',
    );
    const [p] = places(out);
    expect(p?.className).toBe('figure figure-wide');
    expect(out).toContain('id="x"');
    expect(out).toContain('data-k="1"');
    expect(p?.label).toBe(placeholderMarkup('surface').title);
    const quoted = writePlaceholders('<div data-figure="a&quot;b"></div>');
    expect(quoted).toBe('<div data-figure="a&quot;b"></div>');
  });

  it('leaves unknown figures, filled places and places that set their own attributes as they are', () => {
    for (const html of [
      '<div class="figure" data-figure="nope"></div>',
      '<div class="figure" data-figure="lab"><p>kept</p></div>',
      '<div class="figure" data-figure="lab" style="height: 10px"></div>',
      '<div class="figure" role="img" data-figure="lab"></div>',
    ])
      expect(writePlaceholders(html)).toBe(html);
  });
});

describe('the article plugin writes every display equation as its row', () => {
  it('puts each in a labelled scroll box beside its number, the \\tag of its TeX, kept in the MathML', () => {
    const html = builtArticle();
    const sections = join(import.meta.dirname, '..', '..', 'src', 'article', 'sections');
    const tex = readdirSync(sections)
      .filter((f) => f.endsWith('.html'))
      .sort()
      .map((f) => readFileSync(join(sections, f), 'utf8'))
      .join('\n');
    const displays = [...tex.matchAll(/\\\[([\s\S]+?)\\\]/g)].map(
      (m) => /\\tag\{([^}]*)\}/.exec(m[1] ?? '')?.[1],
    );
    // Each row's text runs to the next row: its label, its number and its MathML come first in it.
    const rows = html
      .split('<span class="equation"><span class="katex-display" role="group" aria-label="')
      .slice(1)
      .map((row) => ({
        label: row.slice(0, row.indexOf('"')),
        number: /<span class="equation-number" aria-hidden="true">([^<]*)<\/span><\/span>/.exec(row)?.[1],
        mathml: row.slice(0, row.indexOf('</math>')),
      }));
    expect(displays.length).toBeGreaterThan(15);
    expect(rows.length).toBe(displays.length);
    expect(html).not.toContain('katex-tag');
    rows.forEach(({ label, number, mathml }, k) => {
      const tag = displays[k];
      expect(number).toBe(tag === undefined ? undefined : `(${tag})`);
      expect(label).toBe(
        `${tag === undefined ? 'Equation' : `Equation (${tag})`} (scrolls sideways when wider than the screen)`,
      );
      if (tag !== undefined) expect(mathml).toContain(`<mtext>(${tag})</mtext>`);
    });
  });

  it('fails the build on TeX it cannot typeset', () => {
    expect(() => equationRow('\\frac{1}{')).toThrow();
  });
});
