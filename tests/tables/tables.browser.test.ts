/**
 * Tables 1–3 and their curves in the browser (embed.html?fig=table1|table2|table3|fcurve|table2curve):
 * every cell is the math module's value beside the paper's printed one and the difference, Table 3
 * follows its f control, and the CSV can be downloaded and copied.
 */
import { text } from 'node:stream/consumers';
import type { Page } from 'playwright-core';
import { describe, expect, inject } from 'vitest';
import { coplanarPixelError, requiredF, table1, table2, table3 } from '../../src/math/index.ts';
import published from '../../src/data/published-tables.json';
import { openFigure } from '../support/browser.ts';
import { it } from '../support/page.ts';

interface CellData {
  ours: number;
  paper: number;
  diff: number;
  phi?: number;
  theta?: number;
}

/** The table's cells, row by row, from their data attributes. */
function cells(page: Page): Promise<CellData[][]> {
  return page.$$eval('.compare-table tbody tr', (rows) =>
    rows.map((tr) =>
      [...tr.querySelectorAll('td')].map((td) => ({
        ours: Number(td.dataset.ours),
        paper: Number(td.dataset.paper),
        diff: Number(td.dataset.diff),
        ...(td.dataset.phi ? { phi: Number(td.dataset.phi), theta: Number(td.dataset.theta) } : {}),
      })),
    ),
  );
}

/** Expects every cell to hold `ours[i][j]` (to the last bits the browser's Math may differ in). */
function expectCells(got: CellData[][], ours: number[][], paper: number[][]): void {
  expect(got.length).toBe(ours.length);
  got.forEach((row, i) =>
    row.forEach((c, j) => {
      expect(c.ours).toBeCloseTo(ours[i]?.[j] as number, 9);
      expect(c.paper).toBe(paper[i]?.[j]);
      expect(c.diff).toBeCloseTo((ours[i]?.[j] as number) - (paper[i]?.[j] as number), 9);
    }),
  );
}

describe('the tables', () => {
  it('Table 1: required f per ρ beside the paper’s value and the difference', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=table1');
    const t = table1();
    expectCells(
      await cells(page),
      t.f.map((f) => [f]),
      published.table1.f.map((f) => [f]),
    );
    expect(await page.textContent('.compare-table tbody tr:nth-child(2) td')).toContain('paper 4.06');
  });

  it('Table 2: eq. 6 per ρ and r beside the paper’s value and the difference', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=table2');
    expectCells(await cells(page), table2().error, published.table2.error);
  });

  it('Table 3: follows its f control, with where each extreme lies; CSV downloads and copies', async ({
    page,
  }) => {
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], {
      origin: new URL(inject('baseUrl')).origin,
    });
    await openFigure(page, inject('baseUrl'), 'fig=table3');
    const paper = table3();
    expectCells(await cells(page), paper.max_error, published.table3.max_error);

    const box = page.locator('.table-figure fieldset input[type=number]');
    await box.fill('4.5');
    await page.waitForFunction(() => document.querySelector('caption')?.textContent?.includes('f = 4.5'));
    const t = table3(undefined, undefined, 4.5);
    const got = await cells(page);
    expectCells(got, t.max_error, published.table3.max_error);
    got.forEach((row, i) =>
      row.forEach((c, j) => {
        // Where a flat maximum lies moves with the last bits of Math.exp: compare to 1e-5°.
        expect(c.phi).toBeCloseTo(t.phi_deg[i]?.[j] as number, 5);
        expect(c.theta).toBeCloseTo(t.theta_deg[i]?.[j] as number, 5);
      }),
    );
    expect(await page.textContent('.table-note')).toContain('The paper printed f = 4 only');

    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.click('button:has-text("Download CSV")'),
    ]);
    expect(download.suggestedFilename()).toBe('table3-f4.5.csv');
    // A stream, not a path: the browser may run in another process (the run's shared Chromium).
    const csv = await text(await download.createReadStream());
    const lines = csv.trimEnd().split('\n');
    expect(lines[0]).toBe('r,le_deg,f,ours,paper,difference,phi_deg,theta_deg');
    expect(lines).toHaveLength(1 + 9 * 7);
    const row = (lines[1 + 3] as string).split(',').map(Number);
    expect(row.slice(0, 3)).toEqual([10, 90, 4.5]);
    expect(row[3]).toBeCloseTo(t.max_error[0]?.[3] as number, 9);
    expect(row[4]).toBe(published.table3.max_error[0]?.[3]);
    expect(row[6]).toBeCloseTo(t.phi_deg[0]?.[3] as number, 5);

    await page.click('button:has-text("Copy CSV")');
    await page.waitForFunction(() =>
      document.querySelector('.table-status')?.textContent?.includes('Copied'),
    );
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(csv);
  });
});

describe('the curves', () => {
  /** The traces of the figure's graph div. */
  const curveTraces = (page: Page) =>
    page.evaluate(() => {
      const gd = document.querySelector('.curve-figure .js-plotly-plot') as unknown as {
        data: { name: string; x: number[]; y: number[] }[];
      };
      return gd.data.map(({ name, x, y }) => ({ name, x, y }));
    });

  it('fcurve: eq. 5 over ρ with the paper’s Table 1 points and the f in use', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=fcurve&f=5');
    const [curve, points, inUse] = await curveTraces(page);
    curve?.x.forEach((rho, k) => expect(curve.y[k]).toBeCloseTo(requiredF(rho), 9));
    expect(points?.x).toEqual(published.table1.rho_deg);
    expect(points?.y).toEqual(published.table1.f);
    expect(inUse?.y).toEqual([5, 5]);
  });

  it('table2curve: eq. 6 over ρ for each r of Table 2, with the paper’s points', async ({ page }) => {
    await openFigure(page, inject('baseUrl'), 'fig=table2curve');
    const t = await curveTraces(page);
    expect(t).toHaveLength(2 * 9);
    const r10 = t.find((c) => c.name === 'r = 10');
    r10?.x.forEach((rho, k) => expect(r10.y[k]).toBeCloseTo(coplanarPixelError(rho, 10, 4), 9));
    expect(t.find((c) => c.name === 'paper, r = 10')?.y).toEqual(published.table2.error.map((row) => row[1]));
  });
});
