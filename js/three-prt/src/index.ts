// three-prt: prtkit's precomputed radiance transfer in three.js (docs/threejs.md of prtkit).
export { PRTExtension, PRT_EXTENSION, PRT_FORMAT_VERSION } from './PRTExtension.js';
export { PRTLighting, type SHCoefficients } from './PRTLighting.js';
export {
  PRTMaterial, compressedShading, compressedTexelShading, fullShading, fullTexelShading,
  type CompressedTransfer, type FullTransfer, type PRTShading, type TexelLayout,
} from './PRTMaterial.js';
export { fillClusterConstants, fillLightWeights } from './constants.js';
export { TEX_WIDTH, makeDataTexture, makeIndexTexture } from './dataTexture.js';
export { projectHDR, type ProjectedHDR } from './hdr.js';
export {
  axisAngle, evalSH, fromThreeSH3, mat3Mul, nCoeffs, projectEquirect, quaternionToMat3, rotateSH,
  shRotationBlocks, type Mat3,
} from './sh.js';

export {
  applyWindow, autoWindow, hanningWindow, lanczosWindow, reconstructionMinimum, windowSH, type SHWindow,
  type WindowInfo,
} from './window.js';

/** The package version; it follows prtkit's. */
export const VERSION = '0.1.0';
