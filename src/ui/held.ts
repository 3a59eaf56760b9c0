/**
 * Whether a slider is held: from a pointer going down on one of the controls' sliders until it is released.
 * The controls report their sliders (controls.ts); an expensive figure's redraw pacing reads it
 * (plots/plot-shell.ts settlePacing), so that already the first input of a drag waits for the drag to
 * settle, instead of drawing at once as a lone change does and holding the frames of the drag meanwhile.
 */
let held = false;

/** Makes a pointer held down on `range` count as a drag until it is released (anywhere). */
export function reportHolds(range: HTMLInputElement): void {
  range.addEventListener('pointerdown', () => {
    held = true;
    const release = () => {
      held = false;
      for (const type of ['pointerup', 'pointercancel'] as const) removeEventListener(type, release, true);
    };
    for (const type of ['pointerup', 'pointercancel'] as const) addEventListener(type, release, true);
  });
}

/** Whether a slider is held down now. */
export function sliderHeld(): boolean {
  return held;
}
