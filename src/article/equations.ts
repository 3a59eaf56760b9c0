/**
 * The article's display equations on any width: the build writes each as a row of a scroll box and its
 * number (vite-plugins/equation-rows.ts), so a wide equation scrolls sideways while its number stays in
 * view; here each box fades out at each edge it is cut at (data-cut, styles.css) and is a keyboard stop
 * while it scrolls.
 */
import { keyboardScrollable } from '../ui/scrollable.ts';

/** Watches every equation row's scroll box under `root` (build-time HTML): its cut edges and its tab stop. */
export function watchEquations(root: ParentNode): void {
  const boxes = [...root.querySelectorAll<HTMLElement>('.equation > .katex-display')];
  for (const box of boxes) {
    keyboardScrollable(box);
    box.addEventListener('scroll', () => markCuts([box]), { passive: true });
  }
  // One observer for all: its first report (after the first layout) marks them all, reading every box
  // before writing any, so the start-up forces no layout.
  const sizes = new ResizeObserver((entries) => markCuts(entries.map((e) => e.target as HTMLElement)));
  for (const box of boxes) sizes.observe(box);
}

/** Sets each box's data-cut to the edges its content is cut at ("left", "right", "left right" or none). */
function markCuts(boxes: readonly HTMLElement[]): void {
  const cuts = boxes.map((box) => {
    const left = box.scrollLeft > 1,
      right = box.scrollLeft + box.clientWidth < box.scrollWidth - 1;
    return [left && 'left', right && 'right'].filter(Boolean).join(' ');
  });
  boxes.forEach((box, k) => {
    const cut = cuts[k] as string;
    if (cut) box.dataset.cut = cut;
    else delete box.dataset.cut;
  });
}
