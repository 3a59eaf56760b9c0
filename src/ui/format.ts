/** How the views write numbers (fixed decimals, a true minus sign, never "−0") and errors. */

/** v with `digits` decimals, "−" for negatives, and 0 (not −0) for a value that rounds to zero. */
export function fmt(v: number, digits: number): string {
  const s = v.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s.replace('-', '−');
}

/** An error's message, for a figure's visible note (or a worker's answer). */
export function errorMessage(err: unknown): string {
  return err instanceof Error ? err.message : String(err);
}
