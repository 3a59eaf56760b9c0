import { launch } from '../browser/browser.ts';
const [url, out, w, scheme] = process.argv.slice(2);
const b = await launch();
const page = await b.context.newPage();
await page.emulateMedia({ colorScheme: (scheme ?? 'light') as 'light' | 'dark' });
await page.setViewportSize({ width: Number(w ?? 1280), height: 900 });
const errs: string[] = [];
page.on('pageerror', (e) => errs.push(String(e)));
page.on('console', (m) => { if (m.type() === 'error') errs.push(m.text()); });
await page.goto(url!);
const n = await page.locator('[data-figure]').count();
for (let k = 0; k < n; k++) {
  const f = page.locator('[data-figure]').nth(k);
  await f.scrollIntoViewIfNeeded();
  await f.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 60000 });
}
await page.waitForTimeout(1500);
await page.screenshot({ path: out!, fullPage: true });
const sw = await page.evaluate(() => [document.documentElement.scrollWidth, innerWidth]);
console.log('errors', errs, 'scrollWidth/innerWidth', sw);
await b.close();
