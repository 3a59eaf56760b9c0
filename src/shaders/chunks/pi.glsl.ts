/** π for the reference chunks (the normalisations of src/math/physical-lobes.ts use Math.PI). */
export default /* glsl */ `
const float PI = 3.141592653589793;
`;
