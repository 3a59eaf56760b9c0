/**
 * Tables 1–3 as JSON in the shape of src/data/published-tables.json. JSON has no infinity, so
 * Table 1's f for ρ ≥ 90° (Infinity) is written as the string "Infinity" rather than null.
 * Rows of numbers stay on one line, so the output reads like the published file. Pure.
 */
import type { Tables } from '../math/index.ts';

/** The JSON form of Table 1's f: a number, or "Infinity" where no finite f exists. */
export type JsonF = number | 'Infinity';

/** Tables as the JSON carries them (Table 1's Infinity as a string). */
export type JsonTables = Omit<Tables, 'table1'> & { table1: { rho_deg: number[]; f: JsonF[] } };

/** The object printed by --json. */
function tablesJsonValue(t: Tables): JsonTables {
  return {
    ...t,
    table1: { rho_deg: t.table1.rho_deg, f: t.table1.f.map((f) => (f === Infinity ? 'Infinity' : f)) },
  };
}

/** One JSON object, two-space indented, with arrays of numbers (or strings) kept on one line. */
export function tablesJson(t: Tables): string {
  const text = JSON.stringify(tablesJsonValue(t), null, 2);
  return `${text.replace(/\[\s+([^[\]{}]*?)\s+\]/g, (_, items: string) => `[${items.split(/,\s+/).join(', ')}]`)}\n`;
}
