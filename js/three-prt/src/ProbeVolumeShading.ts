// PRT shading variants lit from a probe volume (docs/volume.md, "Dynamic objects"; prtkit.render.dynamic):
//
//   movingObjectShading: a rigid object with its own vertex PRT at centre c with rotation R (object -> world):
//     L(v)     = L(c) + sum_a ((v - c) . s_a) dL/ds_a(c)     the volume at the centre, its gradient across
//     L_obj(v) = rotate_sh(L(v), R^T)                        into the object's frame: f_obj(d) = f(R d)
//     B(v)     = t_v . L_obj(v)                              the object's own transfer
//   L(c) and dL/ds_a(c) are one query per frame: on the CPU when the source has `query` (the grid: its relit
//   probes, the GLSL's steps), passed as uniforms; otherwise (or `perVertexQuery`) the vertex shader repeats the
//   GLSL `incidentSH` at c in every vertex.
//   probeDisplayShading: each probe of a grid as a small sphere with the irradiance of its own SH,
//     E(n) / pi = sum_lm A_l L_lm Y_lm(n) / pi (Ramamoorthi and Hanrahan 2001, eq. 7); invalid probes magenta.
// The volume is relit (one pass over every probe) in the shading's `update`, i.e. once per light change.
import * as THREE from 'three';
import { FETCH_GLSL, makeDataTexture } from './dataTexture.js';
import type { FullTransfer, PRTShading } from './PRTMaterial.js';
import type { ProbeGrid, ProbeSource } from './ProbeVolume.js';
import { shRotationBlocks, type Mat3 } from './sh.js';

const VERTEX_OUT = 'varying vec3 vPrtRadiance;\n';
const FRAGMENT_VERTEX_RADIANCE = /* glsl */ `
varying vec3 vPrtRadiance;
vec3 prtRadiance(vec3 albedo) { return vPrtRadiance * mix(vec3(1.0), albedo, uPrtAlbedoMul); }
`;

/** GLSL: rotate the n_out bands of L by the block-diagonal SH rotation in uPvRot (band by band). */
function rotateGLSL(order: number): string {
  return /* glsl */ `
uniform float uPvRot[${Array.from({ length: order }, (_, l) => (2 * l + 1) ** 2).reduce((a, b) => a + b, 0)}];
void pvRotate(inout vec3 L[PV_NO2]) {
  vec3 r[PV_NO2];
  int off = 0;
  for (int l = 0; l < ${order}; l++) {
    int w = 2 * l + 1, o = l * l;
    for (int i = 0; i < w; i++) {
      vec3 acc = vec3(0.0);
      for (int j = 0; j < w; j++) acc += uPvRot[off + i * w + j] * L[o + j];
      r[o + i] = acc;
    }
    off += w * w;
  }
  L = r;
}`;
}

/** Flat block-diagonal SH rotation (band by band, row-major blocks) of the 3x3 row-major rotation M. */
function rotationBlocks(M: Mat3, order: number, out: Float32Array) {
  let off = 0;
  for (const b of shRotationBlocks(M, order)) { out.set(b, off); off += b.length; }
}

/** A PRT shading variant for a moving rigid object, with its pose. */
export interface MovingObjectShading extends PRTShading {
  /** Place the object: centre (world) and row-major rotation R (object -> world) of its mesh. */
  setPose(centre: ArrayLike<number>, R: Mat3): void;
  /** Light across the object with the volume's gradients (true) or from its centre only. */
  gradients: boolean;
  readonly source: ProbeSource;
  /** Whether the vertex shader queries the volume itself (false: once per frame on the CPU, as uniforms). */
  readonly perVertexQuery: boolean;
  /**
   * Query the volume at the centre again (CPU query only; setPose and update do): call once per frame (the
   * viewer does, before the object renders), so a change of the source's settings (its visibility test) shows.
   */
  refresh(): void;
}

/**
 * A rigid object's vertex PRT (`t`: the viewer's full packing, samples = vertices) lit by `source` at its pose.
 * The mesh's model matrix must put the object's centre (the point `setPose` names) at its origin's image.
 */
export function movingObjectShading(t: FullTransfer, source: ProbeSource,
                                    { perVertexQuery = false }: { perVertexQuery?: boolean } = {}): MovingObjectShading {
  const S = t.texelsPerVertex, n2 = t.order * t.order, no = source.orderOut, no2 = no * no;
  const onCPU = !perVertexQuery && typeof source.query === 'function';
  // the query at the centre, once per frame: L(c) and the blended gradients dL/ds_a(c), RGB minor
  const objL = new Float32Array(no2 * 3), objDL = new Float32Array(Math.max(source.gradientCount, 1) * no2 * 3);
  const K = Math.min(n2, no2);
  const tex = makeDataTexture(t.samples * S, t.transfer);
  const rot = new Float32Array(Array.from({ length: no }, (_, l) => (2 * l + 1) ** 2).reduce((a, b) => a + b, 0));
  rotationBlocks([1, 0, 0, 0, 1, 0, 0, 0, 1], no, rot);
  const centre = new THREE.Vector3();
  const useGrad = { value: 1 };
  const ch = (k: number) => (t.channels === 3 ? k * n2 : 0);
  const query = onCPU
    ? /* glsl */ `vec3 L[PV_NO2]; vec3 dL[PV_NG];
  for (int i = 0; i < PV_NO2; i++) L[i] = uObjL[i];
  for (int i = 0; i < PV_NG; i++) dL[i] = uObjDL[i];`
    : `vec3 L[PV_NO2]; vec3 dL[PV_NG];
  incidentSH(uObjCentre, L, dL);`;
  const refresh = () => { if (onCPU) source.query!([centre.x, centre.y, centre.z], objL, objDL); };
  const sh: MovingObjectShading = {
    kind: 'moving-object', order: Math.max(t.order, source.orderIn),
    key: `moving-object:${S}:${t.channels}:${source.key}:${onCPU ? 'cpu' : 'gpu'}-query`,
    gpuBytes: (tex.image.data as Float32Array).byteLength,
    source, perVertexQuery: !onCPU,
    uniforms: { ...source.uniforms, uPrtTransfer: { value: tex }, uPvRot: { value: rot }, uObjCentre: { value: centre },
                uObjGradients: useGrad, uObjL: { value: objL }, uObjDL: { value: objDL } },
    vertexHead: `${source.glsl}\n${rotateGLSL(no)}\nuniform highp sampler2D uPrtTransfer;\nuniform vec3 uObjCentre;
uniform float uObjGradients;\nuniform vec3 uObjL[PV_NO2];\nuniform vec3 uObjDL[PV_NG];\n${VERTEX_OUT}${FETCH_GLSL}
float objTransfer(int base, int j) { return prtFetch(uPrtTransfer, base + j / 4)[j % 4]; }`,
    vertexBody: /* glsl */ `{
  ${query}
#if PV_G > 0
  vec3 dv = (modelMatrix * vec4(transformed, 1.0)).xyz - uObjCentre;
  for (int a = 0; a < PV_G; a++) {
    float s = uObjGradients * dot(dv, uPvDirs[a]);
    for (int i = 0; i < PV_NO2; i++) L[i] += s * dL[a * PV_NO2 + i];
  }
#endif
  pvRotate(L);
  int base = gl_VertexID * ${S};
  vec3 c = vec3(0.0);
  for (int i = 0; i < ${K}; i++) {
    c += vec3(objTransfer(base, ${ch(0)} + i), objTransfer(base, ${ch(1)} + i), objTransfer(base, ${ch(2)} + i)) * L[i];
  }
  vPrtRadiance = c;
}`,
    fragmentHead: FRAGMENT_VERTEX_RADIANCE,
    update(light) { source.relight(light); refresh(); },
    setPose(c, R) {
      centre.set(c[0], c[1], c[2]);
      // rotate_sh(L, R^T): the object's frame sees f(R d)
      rotationBlocks([R[0], R[3], R[6], R[1], R[4], R[7], R[2], R[5], R[8]], no, rot);
      refresh();
    },
    refresh,
    get gradients() { return useGrad.value > 0.5; },
    set gradients(on: boolean) { useGrad.value = on ? 1 : 0; },
    dispose() { tex.dispose(); },
  };
  return sh;
}

/** Real SH normalisation K_lm (sqrt 2 folded in for m > 0), index l*l + l + m, m >= 0 (sh.ts evalSH). */
function shNorms(order: number): number[] {
  const k = new Array(order * order).fill(0);
  for (let l = 0; l < order; l++) {
    for (let m = 0; m <= l; m++) {
      let ratio = 1;
      for (let j = l - m + 1; j <= l + m; j++) ratio /= j;
      k[l * l + l + m] = Math.sqrt((2 * l + 1) / (4 * Math.PI) * ratio) * (m ? Math.SQRT2 : 1);
    }
  }
  return k;
}

/** Lambertian band factors A_l (Ramamoorthi and Hanrahan 2001, eq. 8): pi, 2 pi / 3, pi / 4, 0, -pi / 24, ... */
export function lambertianBands(order: number): number[] {
  const a: number[] = [];
  for (let l = 0; l < order; l++) {
    if (l === 0) a.push(Math.PI);
    else if (l === 1) a.push((2 * Math.PI) / 3);
    else if (l % 2) a.push(0);
    else {
      let fact = 1;                                   // l! / (2^l ((l/2)!)^2)
      for (let j = 1; j <= l; j++) fact *= j;
      let half = 1;
      for (let j = 1; j <= l / 2; j++) half *= j;
      a.push(((2 * Math.PI * (l / 2 % 2 ? 1 : -1)) / ((l + 2) * (l - 1))) * (fact / (2 ** l * half * half)));
    }
  }
  return a;
}

const list = (xs: number[]) => xs.map((x) => x.toPrecision(9)).join(', ');

/** GLSL `void pvEvalSH(vec3 d, out float Y[PV_NO2])`, the recurrence of sh.ts evalSH at `order` bands. */
export function evalSHGLSL(order: number): string {
  return /* glsl */ `
const float PV_K[${order * order}] = float[](${list(shNorms(order))});
void pvEvalSH(vec3 d, out float Y[${order * order}]) {
  float cr = 1.0, ci = 0.0, pmm = 1.0;
  for (int m = 0; m < ${order}; m++) {
    if (m > 0) { pmm *= -float(2 * m - 1); float nr = cr * d.x - ci * d.y; ci = cr * d.y + ci * d.x; cr = nr; }
    float p2 = 0.0, p1 = 0.0;
    for (int l = m; l < ${order}; l++) {
      float p = l == m ? pmm : (l == m + 1 ? d.z * float(2 * m + 1) * pmm
                                           : (float(2 * l - 1) * d.z * p1 - float(l + m - 1) * p2) / float(l - m));
      p2 = p1; p1 = p;
      float K = PV_K[l * l + l + m];
      if (m == 0) Y[l * l + l] = K * p;
      else { Y[l * l + l + m] = K * p * cr; Y[l * l + l - m] = K * p * ci; }
    }
  }
}`;
}

/**
 * The probes of `grid` as instanced spheres (instance attribute `pvIndex`): exit radiance E(n) / pi of a white
 * diffuse sphere lit by the probe's own incident SH; probes inside geometry are drawn magenta.
 */
export function probeDisplayShading(grid: ProbeGrid): PRTShading {
  const no = grid.orderOut, no2 = no * no;
  const A = lambertianBands(no);
  return {
    kind: 'probe-display', order: grid.orderIn, key: `probe-display:${grid.key}`, gpuBytes: 0,
    uniforms: { ...grid.uniforms },
    vertexHead: `${grid.glsl}\n${evalSHGLSL(no)}\nattribute float pvIndex;\n${VERTEX_OUT}
const float PV_A[${no}] = float[](${list(A)});`,
    vertexBody: /* glsl */ `{
  int p = int(pvIndex + 0.5);
  float Y[${no2}];
  pvEvalSH(normalize(normal), Y);
  vec3 e = vec3(0.0);
  for (int l = 0; l < ${no}; l++) for (int m = -l; m <= l; m++) e += PV_A[l] * Y[l * l + l + m] * pvProbeSH(p, l * l + l + m);
  e = max(e, vec3(0.0)) / 3.14159265358979;
  vPrtRadiance = pvProbeValid(p) ? e : dot(e, vec3(0.2126, 0.7152, 0.0722)) * vec3(1.0, 0.0, 1.0) + vec3(0.05, 0.0, 0.05);
}`,
    fragmentHead: FRAGMENT_VERTEX_RADIANCE,
    update(light) { grid.relight(light); },
    dispose() {},
  };
}
