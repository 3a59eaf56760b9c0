import { withSite } from './site-server.ts';
await withSite(async (baseUrl, browser) => {
  const res: Record<string, number[]> = {};
  for (let rep = 0; rep < 3; rep++)
    for (const v of ['full', 'nos3d', 'nos3d annot', 'nos3d nocont', 'nos3d nocd', 'nos3d nocont nocd']) {
      const page = await browser.context.newPage();
      await page.goto(new URL('_exp2.html', baseUrl).href);
      await page.waitForFunction(() => (window as any).loaded);
      const r = await page.evaluate((a) => (window as any).go(a), v);
      (res[v] ??= []).push(r[2]);
      await page.close();
    }
  for (const [k, v] of Object.entries(res)) console.log(k.padEnd(20), v.join(' '));
});
