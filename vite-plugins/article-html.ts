/**
 * A Vite plugin for the article: it splices the section fragments of src/article/sections/ into
 * index.html at `<!-- article -->`, and typesets every \( … \) and \[ … \] with KaTeX at build (and dev)
 * time, so the page ships rendered equations, each display one in its row (equation-rows.ts), and no TeX
 * engine (a TeX error fails the build); and it writes each figure's placeholder into its place
 * (figure-places.ts), so that the first paint shows them.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import katex from 'katex';
import type { Plugin } from 'vite';
import { equationRow } from './equation-rows.ts';
import { writePlaceholders } from './figure-places.ts';

const SECTIONS = join(import.meta.dirname, '..', 'src', 'article', 'sections');

/** Replaces \( … \) (inline) by KaTeX's HTML and MathML, and \[ … \] (display) by its equation row. */
function typeset(html: string): string {
  return html.replace(
    /\\\[([\s\S]+?)\\\]|\\\(([\s\S]+?)\\\)/g,
    (_, display: string | undefined, inline: string | undefined) =>
      display !== undefined
        ? equationRow(display.trim())
        : katex.renderToString((inline ?? '').trim(), { throwOnError: true, output: 'htmlAndMathml' }),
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
