/**
 * The shared math of Fisher & Woo, "R.E versus N.H Specular Highlights" (Graphics Gems IV, 1994).
 * Pure TypeScript, no DOM: used by every view, the tables command, the tests and other projects' tests.
 * Angles are in degrees at this boundary.
 *
 * Large exponents: every dot product is clamped to [−1, 1] where it is formed, so every Y stays within
 * [−255, 255]; maxPixelError, maxPixelError90 and bestFactor('max') work in the angle from H and are exact
 * for every finite r and f·r; the samplers (rmsPixelError, bestFactor('rms'), compareToReference, and
 * maxPixelErrorFinite at finite distances) reject r or f·r above MAX_SAMPLED_EXPONENT = 1e8, past which
 * the rounding of their dot products dominates. An f·r that overflows to Infinity is rejected everywhere.
 */
export * as vec3 from './vec3.ts';
export { DEG, acosDeg } from './angles.ts';
export type { Vec3, ReadonlyVec3 } from './vec3.ts';
export { unit, MAX_SAMPLED_EXPONENT } from './validate.ts';
export {
  reflectLight,
  reflectEye,
  halfVector,
  reDot,
  nhDot,
  ehDot,
  alphaDeg,
  betaDeg,
  rhoDeg,
  nuDeg,
} from './vectors.ts';
export { phongSpecular, blinnSpecular, pixelError } from './models.ts';
export {
  coplanarRhoDeg,
  coplanarReFromNh,
  requiredF,
  cosRhoEq7,
  cosRhoEq8H,
  cosRhoEq8,
  reEq9,
  eq10,
  eq11,
  blinnExponent,
  phongExponent,
} from './identities.ts';
export {
  EYE,
  lightInFrame,
  halfVectorInFrame,
  normalFromAngles,
  anglesFromNormal,
  toPaperFrame,
  fromPaperFrame,
  type FrameBasis,
} from './frame.ts';
export {
  coplanarPixelError,
  errorSurface,
  surfaceStats,
  type ErrorSurface,
  type SurfaceOptions,
} from './pixel-error.ts';
export { maxPixelError, type MaxError } from './maxima.ts';
export { coplanarExponentAt, leWhereStdReaches } from './thresholds.ts';
export { PAPER_AXES, table1, table2, table3, computeTables, type TableAxes, type Tables } from './tables.ts';
export {
  gaussLegendre,
  gradedRule,
  hemisphereRule,
  integrateHemisphere,
  negligibleBelow,
  type Rule1D,
  type HemisphereRule,
} from './hemisphere.ts';
export {
  F_RANGE,
  factorRange,
  bestFactor,
  bestFactorLimit,
  rmsPixelError,
  maxPixelError90,
  type BestFactor,
} from './best-factor.ts';
export {
  errorSurfaceFinite,
  maxPixelErrorFinite,
  maxErrorAgainstDistance,
  highlightPoint,
  type FiniteOptions,
  type FiniteSurfaceOptions,
  type DistanceSweepOptions,
  type DistanceSweep,
  type HighlightPoint,
} from './finite.ts';
export {
  beckmannD,
  alphaFromBlinnExponent,
  blinnExponentFromAlpha,
  schlickFresnel,
  cookTorranceG,
  cookTorrance,
  normalizedPhong,
  blinnPhongNormalization,
  normalizedBlinnPhong,
  threeJsBlinnPhong,
  compareToReference,
  type BlinnPhongNormalization,
  type ReferenceLobe,
  type ReferenceOptions,
  type LobeDistance,
  type ReferenceComparison,
} from './physical-lobes.ts';
