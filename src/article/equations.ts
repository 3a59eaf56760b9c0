/**
 * The article's display equations on any width: each becomes a row of a scroll box and its number, so a
 * wide equation scrolls sideways (fading out at each edge it is cut at, styles.css) while its number
 * stays in view; the box is a keyboard stop, labelled with the equation's number, while it scrolls.
 */
import { keyboardScrollable } from '../ui/scrollable.ts';

/** Wraps every KaTeX display equation under `root` (build-time HTML) in its scroll box and number. */
export function fitEquations(root: ParentNode): void {
  for (const display of root.querySelectorAll<HTMLElement>('.katex-display')) {
    if (display.parentElement?.classList.contains('equation')) continue;
    const row = document.createElement('div');
    row.className = 'equation';
    display.replaceWith(row);
    row.append(display);
    const tag = display.querySelector<HTMLElement>('.katex-html > .katex-tag');
    const number = tag?.textContent?.trim() ?? '';
    if (tag) {
      // The visible number moves beside the scroll box; the MathML (what a screen reader reads) keeps it.
      const aside = document.createElement('span');
      aside.className = 'equation-number';
      aside.setAttribute('aria-hidden', 'true');
      aside.textContent = number;
      tag.remove();
      row.append(aside);
    }
    display.setAttribute('role', 'group');
    display.setAttribute(
      'aria-label',
      `${number ? `Equation ${number}` : 'Equation'} (scrolls sideways when wider than the screen)`,
    );
    keyboardScrollable(display);
    markCuts(display);
  }
}

/** Keeps `box`'s data-cut at the edges its content is cut at ("left", "right", "left right" or none). */
function markCuts(box: HTMLElement): void {
  const mark = () => {
    const left = box.scrollLeft > 1,
      right = box.scrollLeft + box.clientWidth < box.scrollWidth - 1;
    const cut = [left && 'left', right && 'right'].filter(Boolean).join(' ');
    if (cut) box.dataset.cut = cut;
    else delete box.dataset.cut;
  };
  box.addEventListener('scroll', mark, { passive: true });
  new ResizeObserver(mark).observe(box);
  mark();
}
