/**
 * A scroll box the keyboard can reach: tabindex 0 while its content overflows it, none otherwise (so a
 * box that fits adds no tab stop). Re-checked, once per animation frame at most, after the box resizes or
 * anything inside it changes (a plot laying itself out again changes only deep descendants' styles).
 */
import { onNextFrame } from './frame.ts';

/** Keeps `el` keyboard-focusable exactly while it scrolls; returns the function that stops watching. */
export function keyboardScrollable(el: HTMLElement): () => void {
  const check = onNextFrame(() => keyStop(el, scrolls(el)));
  const request = check.request;
  const size = new ResizeObserver(request);
  size.observe(el);
  const content = new MutationObserver(request);
  content.observe(el, {
    childList: true,
    subtree: true,
    attributes: true,
    attributeFilter: ['style', 'class', 'width', 'height'],
  });
  request();
  return () => {
    check.cancel();
    size.disconnect();
    content.disconnect();
  };
}

/** Whether `el`'s content overflows it (reads its layout). */
export function scrolls(el: HTMLElement): boolean {
  return el.scrollHeight > el.clientHeight + 1 || el.scrollWidth > el.clientWidth + 1;
}

/** Makes `el` a tab stop (tabindex 0) when `stop`, else removes its tabindex. */
export function keyStop(el: HTMLElement, stop: boolean): void {
  if (stop) el.tabIndex = 0;
  else el.removeAttribute('tabindex');
}
