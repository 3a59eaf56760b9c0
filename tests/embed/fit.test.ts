/** The embed's fitting rules (src/embed/fit.ts) and its messages' parameters (src/embed/messages.ts). */
import { describe, expect, it } from 'vitest';
import { autoSphereSize, embedSearch, fitScale } from '../../src/embed/fit.ts';
import { paramsInForce, requestedFigure } from '../../src/embed/messages.ts';
import { defaultState } from '../../src/state/params.ts';

describe('embedSearch', () => {
  it('takes size=auto out of the query and says so; no size is auto too', () => {
    expect(embedSearch('?fig=sphere&size=auto&le=30')).toEqual({
      search: 'fig=sphere&le=30',
      autoSize: true,
    });
    expect(embedSearch('?fig=sphere').autoSize).toBe(true);
    expect(embedSearch('?fig=sphere&size=128')).toEqual({ search: 'fig=sphere&size=128', autoSize: false });
    // A second size after auto stays, for the parser to note as given twice.
    expect(embedSearch('?size=auto&size=9').search).toBe('size=9');
  });
});

describe('autoSphereSize and fitScale', () => {
  it('is the largest square in the box, within the size parameter’s range', () => {
    expect(autoSphereSize(640, 480)).toBe(480);
    expect(autoSphereSize(300, 500, 60)).toBe(300);
    expect(autoSphereSize(300, 200, 60)).toBe(140);
    expect(autoSphereSize(5, 5)).toBe(16);
    expect(autoSphereSize(5000, 5000)).toBe(2048);
  });
  it('scales a layout of the minimum size into a smaller frame, never up', () => {
    expect(fitScale(240, 180, { width: 480, height: 360 })).toBe(0.5);
    expect(fitScale(240, 180, { width: 320, height: 360 })).toBe(0.5);
    expect(fitScale(1600, 1200, { width: 480, height: 360 })).toBe(1);
  });
});

describe('paramsInForce', () => {
  it('lists what the figure follows, theme and pad, by URL key', () => {
    const s = { ...defaultState(), fig: 'surface' as const, le: 180, cutoff: true };
    expect(paramsInForce('surface', s)).toEqual({
      le: 180,
      r: 10,
      f: 4,
      nl: true,
      view: 'surface',
      theme: 'auto',
      pad: 4,
    });
    expect(paramsInForce('sphere', s, true)).toMatchObject({ size: 'auto', outline: false });
    expect(paramsInForce('table1', s)).toEqual({ theme: 'auto', pad: 4 });
  });
  it('reads the fig the URL asked for, shortened', () => {
    expect(requestedFigure('?fig=nope')).toBe('nope');
    expect(requestedFigure('?le=1')).toBeNull();
    expect(requestedFigure(`?fig=${'x'.repeat(500)}`)?.length).toBe(40);
  });
});
