/** Which settings the controls disable: a distance is unused while its switch says so, unless a figure reads it anyway. */
import { describe, expect, it } from 'vitest';
import { figureRow } from '../../src/figures/registry.ts';
import { defaultState } from '../../src/state/params.ts';
import { inactiveReason } from '../../src/ui/controls.ts';

const lab = figureRow('lab').follows;
const distance = figureRow('distance').follows;

describe('inactiveReason', () => {
  it('disables the eye distance while the eye is at infinity, for figures that follow the switch', () => {
    const s = defaultState();
    expect(s.eye).toBe('inf');
    expect(inactiveReason('eyeDist', s, [lab])).toMatch(/the eye is at infinity/);
    expect(inactiveReason('eyeDist', { ...s, eye: 'near' }, [lab])).toBeNull();
  });

  it('keeps it active when a figure reads it without its switch (the distance figure)', () => {
    expect(distance).toContain('eyeDist');
    expect(distance).not.toContain('eye');
    expect(inactiveReason('eyeDist', defaultState(), [lab, distance])).toBeNull();
  });

  it('disables the light distance for a directional light even on the distance figure, which follows the switch', () => {
    const s = defaultState();
    expect(inactiveReason('lightDist', s, [lab, distance])).toMatch(/directional/);
    expect(inactiveReason('lightDist', { ...s, light: 'point' }, [lab, distance])).toBeNull();
  });

  it('has no reason for a setting without a rule', () => {
    expect(inactiveReason('r', defaultState(), [])).toBeNull();
  });
});
