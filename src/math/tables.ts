/**
 * The paper's Tables 1–3 computed by the module, in the shape of shared/paper/published-tables.json.
 * PAPER_AXES holds only the rows and columns the paper printed (its inputs); every value is computed.
 */
import { coplanarPixelError } from './pixel-error.ts';
import { requiredF } from './identities.ts';
import { maxPixelError } from './maxima.ts';

/** The rows and columns of the paper's Tables 1–3. */
export const PAPER_AXES = {
  table1Rho: [5, 20, 40, 60, 80, 85, 87, 89, 89.5, 89.9],
  table2Rho: [10, 20, 30, 40, 50, 60, 70, 80, 85],
  table2R: [5, 10, 15, 20, 25, 30, 35, 40, 45],
  table3R: [10, 20, 40, 60, 80, 100, 200, 300, 400],
  table3Le: [0, 30, 60, 90, 120, 150, 180],
} as const;

/** Which rows and columns to compute; each defaults to the paper's. */
export interface TableAxes {
  table1Rho?: readonly number[];
  table2Rho?: readonly number[];
  table2R?: readonly number[];
  table3R?: readonly number[];
  table3Le?: readonly number[];
  f?: number;
}

/** Tables 1–3 as published-tables.json lays them out. */
export interface Tables {
  table1: { rho_deg: number[]; f: number[] };
  table2: { r: number[]; rho_deg: number[]; error: number[][]; f: number };
  table3: {
    r: number[];
    le_deg: number[];
    max_error: number[][];
    phi_deg: number[][];
    theta_deg: number[][];
    f: number;
  };
}

/** Table 1: the required f of eq. 5 for each ρ. */
export function table1(rho: readonly number[] = PAPER_AXES.table1Rho): Tables['table1'] {
  return { rho_deg: [...rho], f: rho.map(requiredF) };
}

/** Table 2: eq. 6's coplanar pixel error, error[i][j] for rho[i] and r[j]. */
export function table2(
  rho: readonly number[] = PAPER_AXES.table2Rho,
  r: readonly number[] = PAPER_AXES.table2R,
  f = 4,
): Tables['table2'] {
  return {
    r: [...r],
    rho_deg: [...rho],
    error: rho.map((p) => r.map((s) => coplanarPixelError(p, s, f))),
    f,
  };
}

/** Table 3: the signed maximum of Figure 5's error, max_error[i][j] for r[i] and le[j], with its (φ, θ). */
export function table3(
  r: readonly number[] = PAPER_AXES.table3R,
  le: readonly number[] = PAPER_AXES.table3Le,
  f = 4,
): Tables['table3'] {
  const maxima = r.map((s) => le.map((a) => maxPixelError(a, s, f)));
  return {
    r: [...r],
    le_deg: [...le],
    max_error: maxima.map((row) => row.map((m) => m.value)),
    phi_deg: maxima.map((row) => row.map((m) => m.phiDeg)),
    theta_deg: maxima.map((row) => row.map((m) => m.thetaDeg)),
    f,
  };
}

/** All three tables, for the given axes (the paper's by default). */
export function computeTables(axes: TableAxes = {}): Tables {
  const f = axes.f ?? 4;
  return {
    table1: table1(axes.table1Rho),
    table2: table2(axes.table2Rho, axes.table2R, f),
    table3: table3(axes.table3R, axes.table3Le, f),
  };
}
