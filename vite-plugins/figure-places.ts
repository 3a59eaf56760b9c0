/**
 * The article's figure places as the build writes them: each holds its placeholder (src/figures/places.ts)
 * before any script runs.
 */
import { isFigureName } from '../src/figures/names.ts';
import { placeholderMarkup } from '../src/figures/places.ts';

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
