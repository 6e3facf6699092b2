#version 300 es
// LDPRT vertex shader (prtkit, docs/exports.md "LDPRT glTF"): linear blend skinning of the tangent frame, then
// exit radiance of the zonal-harmonic lobes for SH light uL (prtkit convention: real orthonormal SH, Condon-
// Shortley phase, index l*l+l+m, +Y up). Mono or RGB models (LDPRT_CHANNELS 1 or 3), explicit linears or not
// (LDPRT_LINEAR), RGB light.
//   LDPRT_TABLE 0: full evaluation, sum_l z_l s_l sum_m Y_lm(a) L_lm          O(n^2) per lobe
//   LDPRT_TABLE 1: light-specialised, sum_l z_l f_l(a) from the band table   O(n) per lobe, 64x32 lat-long
//   LDPRT_TABLE 2: the same from a 16x16 cube with a one-texel border
// The tables' bands 0 and 1 are not looked up: f_0 = L_00 and f_1(d) = -L_1-1 d.y + L_10 d.z - L_11 d.x, exact
// in closed form (prtkit.ldprt.evaluate.analytic_bands); bands 2.. are one bilinear lookup each, by the texture
// unit (LDPRT_FILTER 1: one textureLod of a LINEAR-filtered float texture, which needs OES_texture_float_linear;
// the lat-long wraps in S with REPEAT) or by four texelFetch and two mixes (LDPRT_FILTER 0, any context).
// The lat-long band table (uBands) is RGB float, 64 x (32 * ORDER): band l in rows 32 l .. 32 l + 31, row j of a
// band at polar angle pi j / 31 from +Y, column i at azimuth 2 pi i / 64 (longitude wraps), filled per light with
// f_l(d) = s_l sum_m Y_lm(d) L_lm (prtkit.ldprt.evaluate.latlong_tables). The cube table is RGB float,
// 18 x (6 * 18 * ORDER): face f (+X, -X, +Y, -Y, +Z, -Z) of band l in rows (6 l + f) 18 .. + 17, texel (i, j) at
// face coordinates u, v = -1 + (i - 0.5) / 8 (prtkit.ldprt.evaluate.cube_tables: rows 0 and 17, columns 0 and 17
// are the border).
// The text between the ">>> ldprt-functions" and "<<< ldprt-functions" lines is three-prt's LDPRTMaterial
// shader chunk verbatim (js/three-prt/src/ldprtChunks.ts, written by tools/gen_ldprt_chunks.py; a test checks).
// The per-vertex coefficients are too many for vertex attributes (RGB, order 6, 3 lobes: 18 VEC4; WebGL2 has 16
// attributes), so they come from an RGBA float texture uCoef, COEF_WIDTH texels a row, NT texels per vertex
// (index gl_VertexID NT + t): texel (k C + ch) NJ + j is the glTF attribute _LDPRT_ZH{k}_C{ch}_{j}, then with
// LDPRT_LINEAR texel N C NJ + ch is _LDPRT_LINEAR_C{ch} (prtkit.export.gltf_ldprt.coefficient_texels).
precision highp float;
precision highp int;
#ifndef LDPRT_ORDER
#define LDPRT_ORDER 6
#endif
#ifndef LDPRT_LOBES
#define LDPRT_LOBES 2
#endif
#ifndef LDPRT_TABLE
#define LDPRT_TABLE 0
#endif
#ifndef LDPRT_CHANNELS
#define LDPRT_CHANNELS 1
#endif
#ifndef LDPRT_LINEAR
#define LDPRT_LINEAR 0
#endif
#ifndef LDPRT_FILTER
#define LDPRT_FILTER 0
#endif
#define MAX_JOINTS 64

in vec3 position;
in vec3 normal;
in vec4 tangent;
in vec3 color;
in uvec4 joints;
in vec4 weights;
in vec3 ldprtAxis0;
#if LDPRT_LOBES > 1
in vec3 ldprtAxis1;
#endif
#if LDPRT_LOBES > 2
in vec3 ldprtAxis2;
#endif
#if LDPRT_LOBES > 3
in vec3 ldprtAxis3;
#endif

uniform mat4 uJoints[MAX_JOINTS];   // G_joint IBM_joint
uniform mat4 uViewProj;
uniform float uAlbedoApart;         // 1.0: multiply by COLOR_0

out vec3 vRadiance;

// >>> ldprt-functions
#define NC (LDPRT_ORDER * LDPRT_ORDER)
#define NJ ((LDPRT_ORDER + 3) / 4)
#define NT (LDPRT_LOBES * LDPRT_CHANNELS * NJ + LDPRT_LINEAR * LDPRT_CHANNELS)
#define COEF_WIDTH 4096

#ifndef PI
#define PI 3.141592653589793
#endif

uniform vec3 uL[NC];                // radiance SH of the light, RGB
uniform highp sampler2D uBands;     // band table (LDPRT_TABLE 1: lat-long, 2: cube; see above)
uniform highp sampler2D uCoef;      // per-vertex ZH and linears (see above)

// Y_lm(d) for l < LDPRT_ORDER by the recurrence of prtkit.sh.basis (Sloan, JCGT 2013).
void shEval(vec3 d, out float Y[NC]) {
    float c = 1.0, s = 0.0;
    float pmm = 0.28209479177387814;
    for (int m = 0; m < LDPRT_ORDER; ++m) {
        if (m > 0) {
            float cn = d.x * c - d.y * s;
            s = d.x * s + d.y * c;
            c = cn;
            pmm *= -sqrt((2.0 * float(m) + 1.0) / (2.0 * float(m)));
        }
        float k = (m == 0) ? 1.0 : sqrt(2.0);
        float p2 = pmm, p1 = 0.0;
        for (int l = m; l < LDPRT_ORDER; ++l) {
            float p;
            if (l == m) p = pmm;
            else if (l == m + 1) { p = sqrt(2.0 * float(m) + 3.0) * d.z * pmm; p1 = p; }
            else {
                float fl = float(l), fm = float(m);
                float a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
                float b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) / (4.0 * (fl - 1.0) * (fl - 1.0) - 1.0));
                p = a * (d.z * p1 - b * p2);
                p2 = p1;
                p1 = p;
            }
            if (l == m + 1) p2 = pmm;
            int base = l * l + l;
            if (m == 0) Y[base] = p;
            else { Y[base + m] = k * p * c; Y[base - m] = k * p * s; }
        }
    }
}

vec4 coef(int t) {
    int i = gl_VertexID * NT + t;
    return texelFetch(uCoef, ivec2(i % COEF_WIDTH, i / COEF_WIDTH), 0);
}

#if LDPRT_CHANNELS == 3
#define ZC 3
#else
#define ZC 1
#endif

// The four texels and weights of a bilinear lookup of direction d in band 0 of the table; band l adds l * RS
// rows. Computed once per lobe (the angles or the cube face cost more than a band's four fetches).
struct Taps { int c0, c1, r0, rs; float tx, ty; };

#if LDPRT_TABLE == 2
// Bordered cube: the face and coordinates of prtkit.ldprt.evaluate._cube_taps.
Taps tableTaps(vec3 d) {
    vec3 q = abs(d);
    int f;
    float u, v;
    if (q.x >= q.y && q.x >= q.z) {
        if (d.x > 0.0) { f = 0; u = -d.z / q.x; v = -d.y / q.x; } else { f = 1; u = d.z / q.x; v = -d.y / q.x; }
    } else if (q.y >= q.z) {
        if (d.y > 0.0) { f = 2; u = d.x / q.y; v = d.z / q.y; } else { f = 3; u = d.x / q.y; v = -d.z / q.y; }
    } else {
        if (d.z > 0.0) { f = 4; u = d.x / q.z; v = -d.y / q.z; } else { f = 5; u = -d.x / q.z; v = -d.y / q.z; }
    }
    float fx = (u + 1.0) * 8.0 + 0.5, fy = (v + 1.0) * 8.0 + 0.5;
    int i0 = min(int(fx), 16), j0 = min(int(fy), 16);
    return Taps(i0, i0 + 1, f * 18 + j0, 6 * 18, fx - float(i0), fy - float(j0));
}
#else
// Lat-long: rows from the pole angle, columns from the azimuth (wrapping).
Taps tableTaps(vec3 d) {
    float th = acos(clamp(d.y, -1.0, 1.0));
    float ph = atan(d.z, d.x);
    if (ph < 0.0) ph += 2.0 * PI;
    float fy = th / PI * 31.0, fx = ph / (2.0 * PI) * 64.0;
    int j0 = min(int(fy), 30), i0 = int(fx) % 64;
    return Taps(i0, (i0 + 1) % 64, j0, 32, fx - floor(fx), fy - float(j0));
}
#endif

// f_l at the taps: bilinear in band l's rows.
#if LDPRT_FILTER
// The texture unit's bilinear filter at the taps' texel coordinates (texel centres at integer + 0.5; lookups stay
// within band l's rows, so the filter never mixes two bands).
vec3 bandAt(Taps p, int l) {
    vec2 size = vec2(textureSize(uBands, 0));
    vec2 uv = (vec2(float(p.c0) + p.tx, float(p.r0 + l * p.rs) + p.ty) + 0.5) / size;
    return textureLod(uBands, uv, 0.0).rgb;
}
#else
vec3 bandAt(Taps p, int l) {
    int r = p.r0 + l * p.rs;
    vec3 a = mix(texelFetch(uBands, ivec2(p.c0, r), 0).rgb, texelFetch(uBands, ivec2(p.c1, r), 0).rgb, p.tx);
    vec3 b = mix(texelFetch(uBands, ivec2(p.c0, r + 1), 0).rgb, texelFetch(uBands, ivec2(p.c1, r + 1), 0).rgb, p.tx);
    return mix(a, b, p.ty);
}
#endif

// Band l's z_l (RGB) from the lobe's coefficient texels.
#if LDPRT_CHANNELS == 3
#define ZBAND(z, l) vec3(z[(l) / 4][(l) % 4], z[NJ + (l) / 4][(l) % 4], z[2 * NJ + (l) / 4][(l) % 4])
#else
#define ZBAND(z, l) vec3(z[(l) / 4][(l) % 4])
#endif

// Lobe k's exit radiance: its z_l (ZC NJ texels, fetched once) times the lit band sums at its world axis.
vec3 lobe(int k, vec3 axisWorld) {
    vec4 z[ZC * NJ];
    for (int i = 0; i < ZC * NJ; ++i) z[i] = coef(k * ZC * NJ + i);
#if LDPRT_TABLE
    Taps p = tableTaps(axisWorld);
    vec3 d = axisWorld;
    vec3 acc = ZBAND(z, 0) * uL[0] + ZBAND(z, 1) * (d.z * uL[2] - d.y * uL[1] - d.x * uL[3]);
    for (int l = 2; l < LDPRT_ORDER; ++l) acc += ZBAND(z, l) * bandAt(p, l);
#else
    float Y[NC];
    shEval(axisWorld, Y);
    vec3 acc = vec3(0.0);
    for (int l = 0; l < LDPRT_ORDER; ++l) {
        vec3 band = vec3(0.0);
        for (int i = l * l; i < (l + 1) * (l + 1); ++i) band += Y[i] * uL[i];
        acc += ZBAND(z, l) * sqrt(4.0 * PI / (2.0 * float(l) + 1.0)) * band;
    }
#endif
    return acc;
}

// Explicit linears of one channel: t_00 L_00 plus band 1 turned as the vector w = (-t_11, -t_1-1, t_10)
// (prtkit.ldprt.model.band1_to_vector), dotted with L's band 1 as coefficients (-w_y, w_z, -w_x).
float linear(mat3 F, vec4 t, int ch) {
    vec3 w = F * vec3(-t.w, -t.y, t.z);
    return t.x * uL[0][ch] - w.y * uL[1][ch] + w.z * uL[2][ch] - w.x * uL[3][ch];
}

// Exit radiance (RGB, albedo not applied) of the vertex's lobes and linears. A: the vertex's blended skinning
// matrix (rest pose to world, linear part); n0, t0: its rest normal and tangent; axes: its lobe axes in the
// tangent frame. The frame follows the skin as in prtkit.ldprt.skinning.pose_mesh: tangents by A, normals by
// A's cofactor (A^-T up to scale), then Gram-Schmidt.
vec3 ldprtRadiance(mat3 A, vec3 n0, vec3 t0, vec3 axes[LDPRT_LOBES]) {
    vec3 n = normalize(transpose(inverse(A)) * n0);
    vec3 t = normalize(A * t0);
    t = normalize(t - dot(t, n) * n);
    mat3 F = mat3(t, cross(n, t), n);
    vec3 L = vec3(0.0);
    for (int k = 0; k < LDPRT_LOBES; ++k) L += lobe(k, normalize(F * axes[k]));
#if LDPRT_LINEAR
    int lin = LDPRT_LOBES * LDPRT_CHANNELS * NJ;
#if LDPRT_CHANNELS == 3
    L += vec3(linear(F, coef(lin), 0), linear(F, coef(lin + 1), 1), linear(F, coef(lin + 2), 2));
#else
    vec4 t0c = coef(lin);
    L += vec3(linear(F, t0c, 0), linear(F, t0c, 1), linear(F, t0c, 2));
#endif
#endif
    return L;
}
// <<< ldprt-functions

void main() {
    mat4 B = weights.x * uJoints[joints.x] + weights.y * uJoints[joints.y]
           + weights.z * uJoints[joints.z] + weights.w * uJoints[joints.w];
    vec3 axes[LDPRT_LOBES];
    axes[0] = ldprtAxis0;
#if LDPRT_LOBES > 1
    axes[1] = ldprtAxis1;
#endif
#if LDPRT_LOBES > 2
    axes[2] = ldprtAxis2;
#endif
#if LDPRT_LOBES > 3
    axes[3] = ldprtAxis3;
#endif
    vec3 L = ldprtRadiance(mat3(B), normal, tangent.xyz, axes);
    vRadiance = mix(L, L * color, uAlbedoApart);
    gl_Position = uViewProj * (B * vec4(position, 1.0));
}
