import { describe, expect, it } from 'vitest';
import { decade, fromPosition, niceDown, niceUp, POSITIONS, toPosition } from '../../src/ui/log-scale.ts';

const R = { min: 0, max: 1000, low: 0.5, step: 0.5 };
const D = { min: 1.5, max: 20, low: 1.5, step: 0.1 };

describe('the log slider', () => {
  it('puts each decade of r on the same length of track', () => {
    const span = (a: number, b: number) => toPosition(b, R) - toPosition(a, R);
    expect(span(1, 10)).toBe(span(10, 100));
    expect(span(10, 100)).toBe(span(100, 1000));
    // The paper's range 1–100 takes two thirds of the track past 1, not 10 %.
    expect(span(1, 100) / POSITIONS).toBeGreaterThan(0.6);
    expect(toPosition(0, R)).toBe(0);
    expect(toPosition(1000, R)).toBe(POSITIONS);
  });

  it('maps positions back to round values within the range', () => {
    for (let pos = 0; pos <= POSITIONS; pos += 37) {
      const v = fromPosition(pos, R);
      expect(v).toBeGreaterThanOrEqual(R.low);
      expect(v).toBeLessThanOrEqual(R.max);
      expect(Number.isInteger(v / R.step)).toBe(true);
      // Past the step's coarse start (0.5, 1, 1.5 …), a value lands within 1 % of the track of its position.
      if (v >= 5) expect(Math.abs(toPosition(v, R) - pos)).toBeLessThanOrEqual(POSITIONS / 100);
    }
    expect(fromPosition(toPosition(10, R), R)).toBe(10);
  });

  it('steps through 1, 2, 5, 10, 20 … with the arrows, and by decades with Page Up/Down', () => {
    const ups: number[] = [];
    for (let v = 0; ups.length < 9;) ups.push((v = niceUp(v, R)));
    expect(ups).toEqual([0.5, 1, 2, 5, 10, 20, 50, 100, 200]);
    expect(niceUp(40, R)).toBe(50);
    expect(niceDown(40, R)).toBe(20);
    expect(niceDown(10, R)).toBe(5);
    expect(niceDown(0.5, R)).toBe(0);
    expect(niceUp(1000, R)).toBe(1000);
    expect(decade(10, true, R)).toBe(100);
    expect(decade(200, true, R)).toBe(1000);
    expect(decade(10, false, R)).toBe(1);
    expect(decade(1, false, R)).toBe(0.5);
    expect(decade(0.5, false, R)).toBe(0);
  });

  it('keeps distances within [1.5, 20]', () => {
    expect(niceUp(1.5, D)).toBe(2);
    expect(niceUp(5, D)).toBe(10);
    expect(niceUp(10, D)).toBe(20);
    expect(niceDown(2, D)).toBe(1.5);
    expect(niceDown(1.5, D)).toBe(1.5);
    expect(decade(5, true, D)).toBe(20);
    expect(decade(5, false, D)).toBe(1.5);
  });
});
