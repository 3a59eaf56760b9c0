/**
 * The next animation frame, or a short timeout when the browser gives none: Chromium runs no
 * requestAnimationFrame in a cross-origin iframe scrolled out of view (nor in a hidden tab), and a figure
 * that waited for one there would never report itself drawn.
 */

/** How long to wait for an animation frame before going on without one (ms). */
const FRAME_TIMEOUT_MS = 100;

/** Resolves on the next animation frame, or after `timeoutMs` if none comes (an off-screen frame). */
export function nextFrame(timeoutMs = FRAME_TIMEOUT_MS): Promise<void> {
  return new Promise((resolve) => {
    const done = () => {
      cancelAnimationFrame(raf);
      clearTimeout(timer);
      resolve();
    };
    const raf = requestAnimationFrame(done);
    const timer = setTimeout(done, timeoutMs);
  });
}
