import { withSite } from './site-server.ts';
import { writeFileSync } from 'node:fs';
await withSite(async (baseUrl, browser) => {
  const page = await browser.context.newPage();
  const cdp = await browser.context.newCDPSession(page);
  const events: any[] = [];
  cdp.on('Tracing.dataCollected', (d: any) => events.push(...d.value));
  const done = new Promise<void>((r) => cdp.once('Tracing.tracingComplete', () => r()));
  await cdp.send('Tracing.start', {
    categories: 'devtools.timeline,disabled-by-default-devtools.timeline,v8.execute,blink.user_timing',
    transferMode: 'ReportEvents',
  });
  const t0 = Date.now();
  await page.goto(new URL('index.html', baseUrl).href);
  await page.waitForSelector('[data-figure][data-ready="true"]', { timeout: 30_000 });
  const names = await page
    .locator('[data-figure]')
    .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.figure));
  for (const [k] of names.entries()) {
    const fig = page.locator('[data-figure]').nth(k);
    await fig.scrollIntoViewIfNeeded();
    await fig.locator('xpath=self::*[@data-ready="true"]').waitFor({ timeout: 30_000 });
  }
  console.log('all', Date.now() - t0);
  await cdp.send('Tracing.end');
  await done;
  writeFileSync('/tmp/prof/trace.json', JSON.stringify(events));
  const threads = new Map<string, string>();
  for (const e of events) if (e.name === 'thread_name') threads.set(`${e.pid}:${e.tid}`, e.args.name);
  const main = [...threads].filter(([, n]) => n === 'CrRendererMain').map(([k]) => k);
  console.log('threads', [...new Set(threads.values())].join(', '));
  const agg = new Map<string, number>();
  // only complete events ('X') on the main renderer threads; sum durations by name (nested included)
  for (const e of events) {
    if (e.ph !== 'X' || !main.includes(`${e.pid}:${e.tid}`)) continue;
    agg.set(e.name, (agg.get(e.name) ?? 0) + (e.dur ?? 0));
  }
  console.log(
    [...agg]
      .sort((a, b) => b[1] - a[1])
      .slice(0, 40)
      .map(([n, t]) => `${(t / 1000).toFixed(0).padStart(6)} ms ${n}`)
      .join('\n'),
  );
});
