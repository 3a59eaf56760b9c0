/**
 * The article's display equations as the build writes them: KaTeX's display (HTML and MathML) in a scroll
 * box beside its number, so that a wide equation scrolls sideways on a phone while its number stays in view
 * (styles.css; src/article/equations.ts marks the cut edges and makes the box a tab stop while it scrolls).
 * The number is KaTeX's \tag: the MathML keeps it, for a screen reader; the HTML's copy moves beside the box.
 */
import katex from 'katex';

/** The index just past the element that opens at `start` in well-formed `html` (its matching close tag). */
function elementEnd(html: string, start: number, tag: string): number {
  const open = new RegExp(`<${tag}\\b|</${tag}>`, 'g');
  open.lastIndex = start;
  let depth = 0;
  for (let m = open.exec(html); m; m = open.exec(html)) {
    depth += m[0].startsWith('</') ? -1 : 1;
    if (depth === 0) return m.index + m[0].length;
  }
  throw new Error(`unclosed <${tag}> at ${start}`);
}

/** `html` without its first element of class `cls` (KaTeX's output, well-formed), and that element's text. */
function cut(html: string, cls: string): { rest: string; text: string } {
  const start = html.indexOf(`<span class="${cls}">`);
  if (start < 0) return { rest: html, text: '' };
  const end = elementEnd(html, start, 'span');
  const text = html
    .slice(start, end)
    .replace(/<[^>]*>/g, '')
    .trim();
  return { rest: html.slice(0, start) + html.slice(end), text };
}

/** Typesets display TeX `tex` as the article's equation row: its scroll box and, if tagged, its number. */
export function equationRow(tex: string): string {
  const display = katex.renderToString(tex, {
    displayMode: true,
    throwOnError: true,
    output: 'htmlAndMathml',
  });
  const { rest, text: number } = cut(display, 'katex-tag');
  const label = `${number ? `Equation ${number}` : 'Equation'} (scrolls sideways when wider than the screen)`;
  const box = rest.replace(
    /^<span class="katex-display">/,
    `<span class="katex-display" role="group" aria-label="${label}">`,
  );
  if (box === rest) throw new Error('KaTeX display output does not start with its katex-display box');
  const aside = number ? `<span class="equation-number" aria-hidden="true">${number}</span>` : '';
  return `<span class="equation">${box}${aside}</span>`;
}
