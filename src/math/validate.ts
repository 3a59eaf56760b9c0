/** Input checks shared by the math module: each throws a RangeError that names the bad argument. */
import { length, scale, type ReadonlyVec3, type Vec3 } from './vec3.ts';

/** Throws unless `value` is a finite number; returns it. */
export function finite(name: string, value: number): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new RangeError(`${name} must be a finite number, got ${String(value)}`);
  }
  return value;
}

/** Throws unless `value` is a finite number in [min, max]; returns it. */
export function inRange(name: string, value: number, min: number, max: number): number {
  finite(name, value);
  if (value < min || value > max) throw new RangeError(`${name} must be in [${min}, ${max}], got ${value}`);
  return value;
}

/** Throws unless `value` is an integer in [min, max]; returns it. */
export function integerInRange(name: string, value: number, min: number, max: number): number {
  inRange(name, value, min, max);
  if (!Number.isInteger(value)) throw new RangeError(`${name} must be an integer, got ${value}`);
  return value;
}

/** A shininess exponent: finite and ≥ 0 (0 gives a specular of 1 wherever the dot product is ≥ 0). */
export function exponent(name: string, value: number): number {
  return inRange(name, value, 0, Number.MAX_VALUE);
}

/** Throws unless every component of `v` is a finite number; returns it. */
export function finiteVector(name: string, v: ReadonlyVec3): ReadonlyVec3 {
  if (!(Number.isFinite(v[0]) && Number.isFinite(v[1]) && Number.isFinite(v[2]))) {
    throw new RangeError(`${name} must be a finite vector, got [${v.join(', ')}]`);
  }
  return v;
}

/** Throws unless f and the N.H exponent f·r are finite and ≥ 0 (f·r can overflow to Infinity); returns f·r. */
export function blinnExponentOf(r: number, f: number): number {
  exponent('f', f);
  return exponent('f·r', r * f);
}

// Their nodes are dot products, whose rounding (2ε) becomes a relative error of about 2ε·exponent in a
// power.
/** The largest r and f·r the quadratures and the finite-distance search accept. */
export const MAX_SAMPLED_EXPONENT = 1e8;

/** Checks r and f·r against MAX_SAMPLED_EXPONENT (a RangeError naming r or f·r); returns f·r. */
export function sampledExponents(r: number, f: number): number {
  inRange('r', r, 0, MAX_SAMPLED_EXPONENT);
  exponent('f', f);
  return inRange('f·r', r * f, 0, MAX_SAMPLED_EXPONENT);
}

/** out = v/|v|, for vectors given unnormalised (the paper writes [-1,1,0] for its unit vector). */
export function unit(out: Vec3, name: string, v: ReadonlyVec3): Vec3 {
  // Throws a RangeError for a zero or non-finite vector, whose direction is undefined.
  const len = length(v);
  if (!Number.isFinite(len) || len === 0) {
    throw new RangeError(`${name} must be a non-zero finite vector, got [${v.join(', ')}]`);
  }
  return scale(out, v, 1 / len);
}
