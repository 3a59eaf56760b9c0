import { launch } from '/work/main/tests/browser/browser.ts';
const [url, out, w, h] = process.argv.slice(2);
const b = await launch();
const page = await b.context.newPage();
await page.setViewportSize({ width: Number(w ?? 900), height: Number(h ?? 650) });
const errs: string[] = [];
page.on('pageerror', (e) => errs.push(String(e)));
page.on('console', (m) => {
  if (m.type() === 'error') errs.push(m.text());
});
await page.goto(url!);
await page.waitForSelector('[data-ready="true"]', { timeout: 60000 });
await page.waitForTimeout(800);
await page.screenshot({ path: out! });
console.log('errors', errs);
await b.close();
