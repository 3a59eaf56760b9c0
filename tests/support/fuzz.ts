/**
 * `npm run fuzz -- --n 5000 --seed 7`: the URL fuzz (tests/state/url-fuzz.browser.test.ts) with as many
 * URLs as asked, from the seed given (a random one if none), against a fresh build of the site.
 */
import { spawnSync } from 'node:child_process';
import { parseArgs } from 'node:util';

const { values } = parseArgs({
  options: { n: { type: 'string', default: '1000' }, seed: { type: 'string' }, help: { type: 'boolean' } },
});
const n = Number(values.n),
  seed = values.seed === undefined ? Math.floor(Math.random() * 2 ** 31) : Number(values.seed);
if (values.help || !Number.isInteger(n) || n < 1 || !Number.isInteger(seed)) {
  console.log(
    'usage: npm run fuzz -- [--n URLS (a whole number ≥ 1, default 1000)] [--seed S (a whole number)]',
  );
  process.exit(values.help ? 0 : 2);
}
console.log(`URL fuzz: ${n} URLs from seed ${seed}`);
const run = spawnSync(
  'npx',
  ['vitest', 'run', '--project', 'browser', 'tests/state/url-fuzz.browser.test.ts'],
  { stdio: 'inherit', env: { ...process.env, FUZZ_N: String(n), FUZZ_SEED: String(seed) } },
);
process.exit(run.status ?? 1);
