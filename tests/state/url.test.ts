import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultState, PARAMS, type ParamName } from '../../src/state/params.ts';
import { formatParams, parseParams, summariseNotes } from '../../src/state/url.ts';

describe('parseParams', () => {
  it('gives the defaults for an empty query', () => {
    expect(parseParams('')).toEqual({ state: defaultState(), notes: [] });
  });

  it('reads valid values of every kind', () => {
    const { state, notes } = parseParams('?le=135&r=8&f=4.5&nl=1&model=error&size=300&fig=grid');
    expect(notes).toEqual([]);
    expect(state).toMatchObject({
      le: 135,
      r: 8,
      f: 4.5,
      cutoff: true,
      model: 'error',
      size: 300,
      fig: 'grid',
    });
  });

  it('clamps out-of-range numbers to the table range, with a note', () => {
    const { state, notes } = parseParams('le=400&r=-3&size=10.6');
    expect(state.le).toBe(PARAMS.le.max);
    expect(state.r).toBe(PARAMS.r.min);
    expect(state.size).toBe(PARAMS.size.min);
    expect(notes).toHaveLength(3);
    expect(notes[0]).toMatch(/^le=400 is outside 0–180°: using 180$/);
  });

  it('rounds integer parameters', () => {
    const { state, notes } = parseParams('size=300.4');
    expect(state.size).toBe(300);
    expect(notes).toEqual(['size=300.4 is not a whole number: using 300']);
  });

  it('clamps a literal too large for a double (it reads as ±Infinity) like any out-of-range number', () => {
    const { state, notes } = parseParams('le=1e309&r=-1e999');
    expect(state.le).toBe(PARAMS.le.max);
    expect(state.r).toBe(PARAMS.r.min);
    expect(notes).toEqual([`le=1e309 is outside 0–180°: using 180`, `r=-1e999 is outside 0–1000: using 0`]);
  });

  it('replaces garbled values by defaults, with notes that name them', () => {
    const { state, notes } = parseParams('le=NaN&r=1e&f=Infinity&nl=yes&model=<script>&r=2');
    expect(state.le).toBe(PARAMS.le.default);
    expect(state.r).toBe(PARAMS.r.default);
    expect(state.f).toBe(PARAMS.f.default);
    expect(state.cutoff).toBe(PARAMS.cutoff.default);
    expect(state.model).toBe(PARAMS.model.default);
    expect(notes.join('\n')).toMatch(/le="NaN" is not a number/);
    expect(notes.join('\n')).toMatch(/r given twice/);
  });

  it('ignores, with a note, a known parameter the page does not read', () => {
    const { state, notes } = parseParams('fig=grid&le=120', defaultState(), ['le', 'r']);
    expect(state.fig).toBe(PARAMS.fig.default);
    expect(state.le).toBe(120);
    expect(notes).toEqual(['fig does not apply to this page: ignored']);
  });

  it('ignores unknown and prototype-polluting keys, touching nothing else', () => {
    const { state, notes } = parseParams('__proto__=1&constructor=2&toString=3&hasOwnProperty=4');
    expect(state).toEqual(defaultState());
    expect(notes).toHaveLength(4);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(Object.getPrototypeOf(state)).toBe(Object.prototype);
  });

  it('shortens and cleans echoed text', () => {
    const { notes } = parseParams(`le=${'9'.repeat(500)}x%00%1f`);
    expect(notes[0]!.length).toBeLessThan(120);
    expect([...notes[0]!].some((ch) => ch < ' ')).toBe(false);
  });

  it('never yields a value outside its parameter table entry, whatever the query', () => {
    const names = Object.keys(PARAMS) as ParamName[];
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.constantFrom(...names, 'x'), fc.string()), { maxLength: 6 }),
        (pairs) => {
          const q = new URLSearchParams(pairs).toString();
          const { state } = parseParams(q);
          for (const name of names) {
            const p = PARAMS[name],
              v = state[name];
            if (p.kind === 'number') expect(typeof v === 'number' && v >= p.min && v <= p.max).toBe(true);
            else if (p.kind === 'boolean') expect(typeof v).toBe('boolean');
            else expect((p.choices as readonly unknown[]).includes(v)).toBe(true);
          }
        },
      ),
      { numRuns: 300 },
    );
  });
});

describe('formatParams', () => {
  it('writes only what differs from the defaults, and round-trips through parseParams', () => {
    expect(formatParams(defaultState())).toBe('');
    const s = { ...defaultState(), le: 135, r: 8.5, cutoff: true, model: 'nh' as const };
    const q = formatParams(s);
    expect(q).toBe('?le=135&r=8.5&nl=1&model=nh');
    expect(parseParams(q)).toEqual({ state: s, notes: [] });
  });

  it('limits itself to the names it is given', () => {
    expect(formatParams({ ...defaultState(), le: 10, size: 100 }, ['le'])).toBe('?le=10');
  });
});

describe('tracking parameters and long URLs', () => {
  it('ignores well-known tracking keys silently, and still notes other unknown keys', () => {
    const tracking = 'utm_source=a&utm_medium=b&utm_x9=1&UTM_Campaign=c&fbclid=1&gclid=2&msclkid=3&_ga=4';
    expect(parseParams(`${tracking}&le=10`)).toEqual({ state: { ...defaultState(), le: 10 }, notes: [] });
    expect(parseParams('utm=1&utmsource=2&xfbclid=3').notes).toHaveLength(3);
  });

  it('summarises any number of notes in one line and a bounded list', () => {
    const one = summariseNotes(['le="x" is not a number: using 90']);
    expect(one).toEqual({
      line: 'Note: le="x" is not a number: using 90.',
      details: ['le="x" is not a number: using 90'],
    });
    const { notes } = parseParams(Array.from({ length: 5000 }, (_, i) => `k${i}=${'v'.repeat(8)}`).join('&'));
    const many = summariseNotes(notes);
    expect(many.line).toBe(
      'Note: 5000 URL parameters corrected or ignored: unknown parameter "k0" ignored; …',
    );
    expect(many.details).toHaveLength(21);
    expect(many.details.at(-1)).toBe('… and 4980 more');
    expect(many.details.join('').length).toBeLessThan(2000);
  });
});
