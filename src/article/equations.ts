/**
 * The article's display equations on any width: the build writes each as a row of a scroll box and its
 * number (vite-plugins/equation-rows.ts), so a wide equation scrolls sideways while its number stays in
 * view; here each box fades out at each edge it is cut at (data-cut, styles.css) and is a keyboard stop
 * while it scrolls.
 */
import { keyStop, scrolls } from '../ui/scrollable.ts';

/** Watches every equation row's scroll box under `root` (build-time HTML): its cut edges and its tab stop. */
export function watchEquations(root: ParentNode): void {
  const boxes = [...root.querySelectorAll<HTMLElement>('.equation > .katex-display')];
  for (const box of boxes) box.addEventListener('scroll', () => markCuts([box]), { passive: true });
  // One observer for all. It reports a box once laid out and again when its size changes, so a box in a
  // section not yet rendered (content-visibility, styles.css) is read when the section comes near; each
  // report reads every box it names before writing any, so the start-up forces no layout.
  const sizes = new ResizeObserver((entries) => markCuts(entries.map((e) => e.target as HTMLElement)));
  for (const box of boxes) sizes.observe(box);
}

/**
 * Sets each box's data-cut to the edges its content is cut at ("left", "right", "left right" or none),
 * and makes it a tab stop while it scrolls. A box in a section not rendered is left until it is.
 */
function markCuts(all: readonly HTMLElement[]): void {
  const boxes = all.filter((box) => box.checkVisibility({ contentVisibilityAuto: true }));
  const read = boxes.map((box) => {
    const left = box.scrollLeft > 1,
      right = box.scrollLeft + box.clientWidth < box.scrollWidth - 1;
    return { cut: [left && 'left', right && 'right'].filter(Boolean).join(' '), stop: scrolls(box) };
  });
  boxes.forEach((box, k) => {
    const { cut, stop } = read[k] as { cut: string; stop: boolean };
    if (cut) box.dataset.cut = cut;
    else delete box.dataset.cut;
    keyStop(box, stop);
  });
}
