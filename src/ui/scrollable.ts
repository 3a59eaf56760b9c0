/**
 * A scroll box the keyboard can reach: tabindex 0 while its content overflows it, none otherwise (so a
 * box that fits adds no tab stop), re-checked a frame after it or its content (two levels down) resizes,
 * once the content's own resize handling has laid it out again.
 */

/** Keeps `el` keyboard-focusable exactly while it scrolls; returns the function that stops watching. */
export function keyboardScrollable(el: HTMLElement): () => void {
  let frame = 0;
  const check = () => {
    frame = 0;
    const scrolls = el.scrollHeight > el.clientHeight + 1 || el.scrollWidth > el.clientWidth + 1;
    if (scrolls) el.tabIndex = 0;
    else el.removeAttribute('tabindex');
  };
  const request = () => {
    if (!frame) frame = requestAnimationFrame(check);
  };
  const sizes = new ResizeObserver(request);
  const watch = () => {
    for (const e of [el, ...el.querySelectorAll<HTMLElement>(':scope > *, :scope > * > *')]) sizes.observe(e);
    request();
  };
  const children = new MutationObserver(watch);
  children.observe(el, { childList: true });
  watch();
  return () => {
    cancelAnimationFrame(frame);
    sizes.disconnect();
    children.disconnect();
  };
}
