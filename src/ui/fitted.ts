/**
 * A fitted box: in an embed the figure's root has the frame's size (src/embed/fit.ts sets it and marks the
 * root here), and a figure that can lay itself out for a box of any shape (Figures 2 and 3) reads that box;
 * elsewhere (the article) there is none, and the figure follows its column and the window.
 */

/** A box's content size in CSS px. */
export interface BoxSize {
  width: number;
  height: number;
}

/** Marks `root` as a box of fixed size that its figure fills. */
export function markFitted(root: HTMLElement): void {
  root.dataset.fitted = '';
}

/** The content box (CSS px, less its padding) of `root` when it is a fitted box, else null. */
export function fittedBox(root: HTMLElement): BoxSize | null {
  if (root.dataset.fitted === undefined) return null;
  const cs = getComputedStyle(root);
  const px = (v: string) => parseFloat(v) || 0;
  return {
    width: root.clientWidth - px(cs.paddingLeft) - px(cs.paddingRight),
    height: root.clientHeight - px(cs.paddingTop) - px(cs.paddingBottom),
  };
}

/** The bottom edge of `el` in its offset parent's layout px (untouched by a scale transform on the way). */
export function offsetBottom(el: HTMLElement): number {
  return el.offsetTop + el.offsetHeight;
}

/** The lowest edge (layout px, from the offset parent) of a figure's own holder. */
export function holderBottom(el: HTMLElement, root: HTMLElement): number {
  // The holder is `el`'s parent when the figure wraps `el` in one of its own (the CPU drawing adds its note
  // there), else `el`; `root`'s other children do not count (a placeholder that goes once the figure is
  // drawn).
  const holder = el.parentElement && el.parentElement !== root ? el.parentElement : el;
  const parts = holder === el ? [el] : [...holder.children].filter((c) => c instanceof HTMLElement);
  return Math.max(offsetBottom(el), ...parts.map(offsetBottom));
}
