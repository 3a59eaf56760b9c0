import { maxPixelErrorFinite } from '../../src/math/index.ts';
const o = { leDeg: 170, r: 1000, f: 16, eyeDist: 20 };
for (let k = 0; k < 3; k++) maxPixelErrorFinite(o);
const t0 = performance.now();
for (let k = 0; k < 10; k++) maxPixelErrorFinite(o);
console.log((performance.now() - t0) / 10, maxPixelErrorFinite(o));
