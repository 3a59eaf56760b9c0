/** How the views write numbers: fixed decimals, a true minus sign, and never "−0". */

/** v with `digits` decimals, "−" for negatives, and 0 (not −0) for a value that rounds to zero. */
export function fmt(v: number, digits: number): string {
  const s = v.toFixed(digits);
  return Number(s) === 0 ? (0).toFixed(digits) : s.replace('-', '−');
}
