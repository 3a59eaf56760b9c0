/**
 * The URL as a view of the state: parse and validate query parameters once, here. Bad values fall back
 * to the default and out-of-range numbers are clamped, each with a note for the reader; unknown
 * parameters (including `__proto__` and friends) are ignored with a note, and the well-known tracking
 * parameters links pick up on their way (utm_*, fbclid, gclid, …) are ignored silently. Nothing from the
 * URL is used as a key: only the names in PARAMS are looked up.
 */
import { defaultState, PARAMS, urlKey, type Param, type ParamName, type State } from './params.ts';

/** A parsed URL: the state it describes and what had to be corrected. */
export interface ParsedParams {
  state: State;
  notes: string[];
}

const MAX_SHOWN = 40;

/** Each parameter by its URL key. */
const BY_KEY = new Map((Object.keys(PARAMS) as ParamName[]).map((name) => [urlKey(name), name]));

/** How many notes the details of summariseNotes list; the rest are counted. */
const MAX_LISTED = 20;

/** Campaign and click-tracking keys that mail, ads and social sites append to links: not the reader's doing. */
const TRACKING_KEY =
  /^(utm_[\w.-]*|fbclid|gclid|gclsrc|dclid|gbraid|wbraid|msclkid|yclid|twclid|ttclid|igshid|li_fat_id|mc_cid|mc_eid|_ga|_gl|_hsenc|_hsmi|mkt_tok|oly_anon_id|oly_enc_id|vero_id|s_cid|ref_src)$/i;

/** The text of a URL value, shortened and stripped of control characters, for a note. */
function shown(raw: string): string {
  const clean = [...raw].filter((ch) => ch >= ' ' && ch !== '\u007f').join('');
  return clean.length > MAX_SHOWN ? `${clean.slice(0, MAX_SHOWN)}…` : clean;
}

/** One parameter's value from its URL text, or a note saying why the default (or a clamp) was used. */
function parseValue(name: string, p: Param, raw: string): { value: unknown; note?: string } {
  switch (p.kind) {
    case 'number': {
      const text = raw.trim();
      // A well-formed literal too large for a double (1e999) reads as ±Infinity and is clamped below.
      const v = /^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(text) ? Number(text) : NaN;
      if (Number.isNaN(v))
        return { value: p.default, note: `${name}="${shown(raw)}" is not a number: using ${p.default}` };
      const c = Math.min(p.max, Math.max(p.min, v));
      if (c !== v)
        return { value: c, note: `${name}=${shown(raw)} is outside ${p.min}–${p.max}${p.unit}: using ${c}` };
      if ('integer' in p && p.integer && !Number.isInteger(v))
        return {
          value: Math.round(v),
          note: `${name}=${shown(raw)} is not a whole number: using ${Math.round(v)}`,
        };
      return { value: v };
    }
    case 'boolean':
      if (raw === '1' || raw === 'true') return { value: true };
      if (raw === '0' || raw === 'false') return { value: false };
      return {
        value: p.default,
        note: `${name}="${shown(raw)}" should be 0 or 1: using ${p.default ? 1 : 0}`,
      };
    case 'choice':
      if (p.choices.includes(raw)) return { value: raw };
      return {
        value: p.default,
        note: `${name}="${shown(raw)}" should be one of ${p.choices.join(', ')}: using ${p.default}`,
      };
  }
}

/** Parses a query string (`?le=90&r=10`) into a validated state and notes on what was corrected. */
export function parseParams(
  search: string,
  base: State = defaultState(),
  reads: readonly ParamName[] = Object.keys(PARAMS) as ParamName[],
): ParsedParams {
  // A known parameter outside `reads` (the page's own, e.g. fig in the article) is ignored with a note.
  const state = { ...base };
  const notes: string[] = [];
  const seen = new Set<string>();
  for (const [key, raw] of new URLSearchParams(search)) {
    if (TRACKING_KEY.test(key)) continue;
    const name = BY_KEY.get(key);
    if (name === undefined) {
      notes.push(`unknown parameter "${shown(key)}" ignored`);
      continue;
    }
    if (seen.has(key)) {
      notes.push(`${key} given twice: using the first`);
      continue;
    }
    seen.add(key);
    if (!reads.includes(name)) {
      notes.push(`${key} does not apply to this page: ignored`);
      continue;
    }
    const { value, note } = parseValue(key, PARAMS[name], raw);
    (state as Record<ParamName, unknown>)[name] = value;
    if (note) notes.push(note);
  }
  return { state, notes };
}

/** The notes of a URL as one line for the page (how many, and the first) and a bounded list for on demand. */
export function summariseNotes(notes: readonly string[]): { line: string; details: string[] } {
  const n = notes.length;
  const line =
    n === 1 ? `Note: ${notes[0]}.` : `Note: ${n} URL parameters corrected or ignored: ${notes[0] ?? ''}; …`;
  const details = notes.slice(0, MAX_LISTED);
  if (n > MAX_LISTED) details.push(`… and ${n - MAX_LISTED} more`);
  return { line, details };
}

/** The query string for a state: only the parameters that differ from their defaults, in table order. */
export function formatParams(
  state: State,
  names: readonly ParamName[] = Object.keys(PARAMS) as ParamName[],
): string {
  const q = new URLSearchParams();
  for (const name of names) {
    const p = PARAMS[name],
      v = state[name];
    if (v === p.default) continue;
    q.set(urlKey(name), typeof v === 'boolean' ? (v ? '1' : '0') : String(v));
  }
  const s = q.toString();
  return s ? `?${s}` : '';
}
