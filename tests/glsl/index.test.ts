/**
 * The package's GLSL entry: each chunk under the name of the function it defines, every chunk that mirrors
 * a math function among them, `all` holding each once after the chunks it calls, and each the very text
 * that the GPU-vs-TypeScript test compiles (MATH_GLSL).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import * as glsl from '../../src/glsl/index.ts';
import { MATH_GLSL } from '../../src/shaders/specular-glsl.ts';

const CHUNKS = join(import.meta.dirname, '../../src/shaders/chunks');
const named = Object.entries(glsl).filter(
  (e): e is [string, string] => typeof e[1] === 'string' && e[0] !== 'all',
);
const names = named.map(([name]) => name);

/** The GLSL names a chunk defines at its top level (functions and constants). */
function defines(chunk: string): string[] {
  return [...chunk.matchAll(/^(?:const\s+)?(?:float|int|bool|vec[234])(?:\[\d*\])?\s+(\w+)\s*[(=[]/gm)].map(
    (m) => m[1] as string,
  );
}

describe('the GLSL entry', () => {
  it('names each chunk for the one function or constant it defines', () => {
    expect(names.length).toBeGreaterThan(10);
    for (const [name, chunk] of named) expect(defines(chunk), name).toEqual([name]);
  });

  it('holds every chunk that mirrors a math function', () => {
    const mirrored = readdirSync(CHUNKS)
      .map((file) => /GLSL mirror of (\w+) \(src\/math\//.exec(readFileSync(join(CHUNKS, file), 'utf8'))?.[1])
      .filter((name): name is string => name !== undefined);
    expect(mirrored.length).toBeGreaterThan(10);
    expect(names).toEqual(expect.arrayContaining(mirrored));
  });

  it('is the text the GPU-vs-TypeScript test compiles', () => {
    for (const [name, chunk] of named) expect(MATH_GLSL.includes(chunk), name).toBe(true);
  });

  it('puts every chunk in `all` once, after each chunk it uses', () => {
    const at = named.map(([name, chunk]) => ({ name, chunk, start: glsl.all.indexOf(chunk) }));
    for (const { name, chunk, start } of at) {
      expect(start, name).toBeGreaterThanOrEqual(0);
      expect(glsl.all.indexOf(chunk, start + 1), `${name} twice`).toBe(-1);
    }
    expect(at.reduce((sum, { chunk }) => sum + chunk.length, 0)).toBe(glsl.all.length);
    for (const { name, chunk, start } of at) {
      for (const used of names.filter(
        (other) => other !== name && new RegExp(`\\b${other}\\b`).test(chunk),
      )) {
        const definedAt = at.find((c) => c.name === used)?.start ?? Infinity;
        expect(definedAt, `${name} uses ${used}`).toBeLessThan(start);
      }
    }
  });
});
