/**
 * A Vite plugin for the article: it splices the section fragments of src/article/sections/ into
 * index.html at `<!-- article -->`, and typesets every \( … \) and \[ … \] with KaTeX at build (and dev)
 * time, so the page ships rendered equations and no TeX engine (a TeX error fails the build), and writes
 * each figure's placeholder into its place, so that the first paint shows them.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import katex from 'katex';
import type { Plugin } from 'vite';
import { isFigureName } from '../src/figures/names.ts';
import { placeholderMarkup } from '../src/figures/places.ts';

const SECTIONS = join(import.meta.dirname, '..', 'src', 'article', 'sections');

/** Replaces \( … \) (inline) and \[ … \] (display) in `html` by KaTeX's HTML and MathML. */
function typeset(html: string): string {
  return html.replace(
    /\\\[([\s\S]+?)\\\]|\\\(([\s\S]+?)\\\)/g,
    (_, display: string | undefined, inline: string | undefined) =>
      katex.renderToString((display ?? inline ?? '').trim(), {
        displayMode: display !== undefined,
        throwOnError: true,
        output: 'htmlAndMathml',
      }),
  );
}

/** `text` safe inside an HTML attribute value or element. */
const escapeHtml = (text: string) => text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);

/**
 * Writes into every empty `<div … data-figure="NAME"></div>` of `html` that figure's placeholder
 * (src/figures/places.ts; ui/placeholder.ts adopts it), so that the first paint, before any script runs,
 * shows each figure's title and status in its reserved room. Unknown names are left for the page to report.
 */
export function writePlaceholders(html: string): string {
  return html.replace(
    /<div\b([^>]*?)\sdata-figure="([^"]*)"([^>]*)>\s*<\/div>/g,
    (whole, before: string, name: string, after: string) => {
      if (!isFigureName(name) || /\s(style|role|aria-label|aria-busy)=/.test(before + after)) return whole;
      const m = placeholderMarkup(name);
      const attributes = Object.entries(m.attributes)
        .map(([key, value]) => ` ${key}="${escapeHtml(value)}"`)
        .join('');
      const style = Object.entries(m.style)
        .map(([key, value]) => `${key}: ${value}`)
        .join('; ');
      return (
        `<div${before} data-figure="${name}"${after}${attributes} style="${escapeHtml(style)}">` +
        `<div class="figure-placeholder"><p class="figure-placeholder-title">${escapeHtml(m.title)}</p>` +
        `<p class="figure-placeholder-status" role="status">${escapeHtml(m.status)}</p></div></div>`
      );
    },
  );
}

/** The section fragments in file-name order, concatenated. */
function sections(): string {
  return readdirSync(SECTIONS)
    .filter((f) => f.endsWith('.html'))
    .sort()
    .map((f) => readFileSync(join(SECTIONS, f), 'utf8'))
    .join('\n');
}

/** The KaTeX fonts most of the article's text uses, preloaded so that they do not swap in after first paint. */
const PRELOADED_FONTS = /(^|\/)KaTeX_(Main-Regular|Math-Italic)-[\w-]+\.woff2$/;

/**
 * The plugins: index.html gets the typeset sections (other pages are typeset as they are) and, in a
 * build, preload links for PRELOADED_FONTS, found under their hashed names in the bundle.
 */
export function articleHtml(): Plugin[] {
  return [
    {
      name: 'renh-article-html',
      configureServer(server) {
        server.watcher.add(SECTIONS);
        server.watcher.on('change', (file) => {
          if (file.startsWith(SECTIONS)) server.ws.send({ type: 'full-reload' });
        });
      },
      transformIndexHtml: {
        order: 'pre',
        handler: (html) => writePlaceholders(typeset(html.replace('<!-- article -->', () => sections()))),
      },
    },
    {
      name: 'renh-article-fonts',
      apply: 'build',
      transformIndexHtml: {
        order: 'post',
        handler: (_html, ctx) =>
          !ctx.bundle || !ctx.filename.endsWith('index.html')
            ? []
            : Object.keys(ctx.bundle)
                .filter((name) => PRELOADED_FONTS.test(name))
                .map((name) => ({
                  tag: 'link',
                  attrs: {
                    rel: 'preload',
                    as: 'font',
                    type: 'font/woff2',
                    crossorigin: '',
                    href: `./${name}`,
                  },
                  injectTo: 'head' as const,
                })),
      },
    },
  ];
}
