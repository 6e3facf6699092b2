// three-prt: prtkit's precomputed radiance transfer in three.js (docs/threejs.md of prtkit).
export { PRTExtension, PRT_EXTENSION, PRT_FORMAT_VERSION } from './PRTExtension.js';
export { PRTLighting, type SHCoefficients } from './PRTLighting.js';
export {
  PRTMaterial, compressedShading, compressedTexelShading, fullShading, fullTexelShading,
  type CompressedTransfer, type FullTransfer, type PRTShading, type TexelLayout,
} from './PRTMaterial.js';
export {
  GlossyPRTMaterial, MAX_GLOSSY_LOBES, MAX_GLOSSY_ORDER, fillMatrixConstants, glossyShading, shEvalGLSL,
  type GlossyLobe, type GlossyTransfer,
} from './GlossyPRTMaterial.js';
export { fillClusterConstants, fillLightWeights } from './constants.js';
export { lightMapOrder, lightMapVector } from './localLights.js';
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
export {
  LDPRTMaterial, LDPRTTables, ldprtShading, ldprtTexelsPerVertex, tableDirections, CUBE_SIZE, LATLONG_SIZE,
  type LDPRTEvaluation, type LDPRTFilter, type LDPRTModel, type LDPRTShading,
} from './LDPRTMaterial.js';
export { LDPRTExtension, packLDPRTAttributes, type LDPRTAssetInfo, type LDPRTExtensionOptions } from './LDPRTExtension.js';
export { LDPRT_GLSL } from './ldprtChunks.js';
export { ProbeGrid, type ProbeGridData, type ProbeSource } from './ProbeVolume.js';
export { ProbeTetra, type ProbeTetraData } from './ProbeTetra.js';
export {
  evalSHGLSL, lambertianBands, movingObjectShading, probeDisplayShading, type MovingObjectShading,
} from './ProbeVolumeShading.js';
export { ProbeQueryPass } from './ProbeQuery.js';
export {
  BSplineVolume, prvControlPointShading, type BSplineLevelData, type BSplineVolumeData,
} from './BSplineVolume.js';
export {
  ParamsLobes, thicknessTap, wrinkleTaps, type ParamsTable, type TranslucencyTable, type WrinkleTable,
} from './ParamsMaterial.js';
