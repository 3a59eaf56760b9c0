/**
 * Every live number of the prose, for each parameter it reads at its minimum, maximum and default (from
 * the parameter table): a number, or a sentence saying why there is none; never "—", NaN or an error.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { LIVE } from '../../src/article/live.ts';
import { defaultState, PARAMS, type ParamName } from '../../src/state/params.ts';

const SECTIONS = join(import.meta.dirname, '..', '..', 'src', 'article', 'sections');

/** The data-live names the article's sections use. */
const used = readdirSync(SECTIONS)
  .filter((f) => f.endsWith('.html'))
  .flatMap((f) => [...readFileSync(join(SECTIONS, f), 'utf8').matchAll(/data-live="([^"]+)"/g)])
  .map((m) => m[1] as string);

/** The minimum, maximum and default of a parameter (every value of a boolean or a choice). */
function extremes(name: ParamName): unknown[] {
  const p = PARAMS[name];
  if (p.kind === 'number') return [p.min, p.max, p.default];
  if (p.kind === 'boolean') return [false, true];
  return [...p.choices];
}

/** A number as the prose writes it (fmt: a true minus sign, fixed decimals, maybe degrees). */
const NUMBER = /^−?\d+(\.\d+)?°?$/;
/** A sentence in a number's place: why there is none. */
const SENTENCE = /^(undefined \(.+\)|none in range)$/;

describe('live numbers', () => {
  it('the article uses only names that exist, and every live number is used', () => {
    expect(used.length).toBeGreaterThan(20);
    expect(used.filter((n) => !Object.hasOwn(LIVE, n))).toEqual([]);
    expect(Object.keys(LIVE).filter((n) => !used.includes(n))).toEqual([]);
  });

  const read = [...new Set(Object.values(LIVE).flatMap((l) => l.reads))];
  it('read only parameters of the table', () => {
    expect(read.every((n) => Object.hasOwn(PARAMS, n))).toBe(true);
  });

  for (const name of read)
    for (const value of extremes(name))
      // r = 1000 makes the surface statistics and finite-eye searches slow (seconds on a loaded machine).
      it(
        `${name}=${String(value)}: every live number has a value or a sentence`,
        { timeout: 120_000 },
        () => {
          const state = { ...defaultState(), [name]: value };
          const bad: string[] = [];
          for (const [key, live] of Object.entries(LIVE)) {
            let text: string;
            try {
              text = live.text(state);
            } catch (err) {
              text = `threw ${String(err)}`;
            }
            if (!NUMBER.test(text) && !SENTENCE.test(text)) bad.push(`${key}: ${text}`);
          }
          expect(bad).toEqual([]);
        },
      );

  it('f·r = 0 gives the reference ratio a sentence, not a number', () => {
    for (const patch of [{ r: 0 }, { f: 0 }])
      expect(LIVE['ref-ratio']?.text({ ...defaultState(), ...patch })).toBe(
        'undefined (no N.H lobe at f·r = 0)',
      );
  });
});
