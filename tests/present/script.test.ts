/**
 * The presentation's script (src/present/script.ts): the key states the issue lists, in order, each on a
 * figure of the registry, with captions whose numbers come from the math module (checked here against the
 * paper's: 63.75 levels at [L,E] = 90° with f = 4 for every r, Table 3).
 */
import { describe, expect, it } from 'vitest';
import { isFigureName } from '../../src/figures/names.ts';
import { maxPixelError } from '../../src/math/index.ts';
import { SCRIPT } from '../../src/present/script.ts';
import { defaultState } from '../../src/state/params.ts';
import { fmt } from '../../src/ui/format.ts';

const stateOf = (k: number) => ({ ...defaultState(), ...SCRIPT[k]?.patch });

describe('the presentation script', () => {
  it('steps through the five [L,E] of Figure 2, r = 10/40/200 and f = 1/2/4/6', () => {
    expect(SCRIPT.every((s) => isFigureName(s.figure))).toBe(true);
    const lab = SCRIPT.map((s, k) => ({ s, k })).filter(({ s }) => s.figure === 'lab');
    expect(lab.slice(0, 5).map(({ k }) => stateOf(k).le)).toEqual([0, 45, 90, 135, 160]);
    expect(lab.slice(5).map(({ k }) => stateOf(k).f)).toEqual([1, 2, 4, 6]);
    const surfaces = SCRIPT.map((s, k) => ({ s, k })).filter(({ s }) => s.figure === 'surface');
    expect(surfaces.slice(0, 3).map(({ k }) => stateOf(k).r)).toEqual([10, 40, 200]);
    expect(SCRIPT.some((s) => s.figure === 'fcurve' || s.figure === 'table2curve')).toBe(true);
    expect(SCRIPT.some((s) => s.figure === 'normal')).toBe(true);
  });

  it('captions each step with the math module’s numbers for its state', () => {
    SCRIPT.forEach((s, k) => {
      const state = stateOf(k);
      const text = s.caption(state);
      expect(text, `step ${k + 1}`).not.toMatch(/NaN|undefined|Infinity/);
      if (s.figure === 'lab') expect(text).toContain(fmt(maxPixelError(state.le, state.r, state.f).value, 2));
    });
  });

  it('ends on the maximum at [L,E] = 90°: the paper’s 63.75 levels', () => {
    const last = SCRIPT.length - 1;
    expect(stateOf(last).le).toBe(90);
    expect(SCRIPT[last]?.caption(stateOf(last))).toContain('63.75');
    expect(SCRIPT[last]?.caption({ ...stateOf(last), r: 200 })).toContain('63.75');
  });
});
