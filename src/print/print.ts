/**
 * Printing the article (a handout): every figure as drawn at the current settings, with no controls
 * (print.css). Ctrl+P cannot wait for figures still to be drawn, so the page's Print button first mounts
 * every figure that has not mounted and waits until all are drawn; so does the print preview of a browser
 * that switches to print media first (`matchMedia('print')`), which then sets data-print-ready="true" on
 * <html>. Just before printing (beforeprint), the WebGL canvases are copied into pictures (snapshot.ts).
 */
import './print.css';
import { clearSnapshots, snapshotAll } from './snapshot.ts';

/** Resolves after two animation frames: a state change and the redraws it schedules have reached every view. */
const twoFrames = () =>
  new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve())));

/** Binds printing to the page (every figure mounted and drawn first, by `mountRest`); returns the Print button. */
export function bindPrint(mountRest: () => Promise<void>): HTMLButtonElement {
  // `mountRest` mounts the figures not yet mounted and resolves once every figure is drawn (ui/mount.ts).
  const html = document.documentElement;
  let preparing: Promise<void> | null = null;
  const prepare = () => {
    delete html.dataset.printReady;
    preparing ??= mountRest()
      .then(twoFrames)
      .then(() => {
        html.dataset.printReady = 'true';
        preparing = null;
      });
    return preparing;
  };
  const media = matchMedia('print');
  media.addEventListener('change', (e) => {
    if (e.matches) void prepare();
  });
  if (media.matches) void prepare();
  addEventListener('beforeprint', () => {
    void prepare();
    snapshotAll(document);
  });
  addEventListener('afterprint', () => clearSnapshots(document));
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'print-button';
  button.textContent = 'Print';
  button.title = 'Print the article with every figure drawn at these settings';
  button.addEventListener('click', () => {
    button.disabled = true;
    button.textContent = 'Drawing every figure…';
    void prepare().then(() => {
      button.disabled = false;
      button.textContent = 'Print';
      print();
    });
  });
  return button;
}
