#version 300 es
// LDPRT vertex shader (prtkit, docs/exports.md "LDPRT glTF"): linear blend skinning of the tangent frame, then
// exit radiance of the zonal-harmonic lobes for SH light uL (prtkit convention: real orthonormal SH, Condon-
// Shortley phase, index l*l+l+m, +Y up). Mono models (c = 1, attributes _LDPRT_*_C0_*); RGB light.
//   LDPRT_TABLE 0: full evaluation, sum_l z_l s_l sum_m Y_lm(a) L_lm          O(n^2) per lobe
//   LDPRT_TABLE 1: light-specialised, sum_l z_l f_l(a) from the band table   O(n) per lobe
// The band table (uBands) is RGB float, 64 x (32 * ORDER): band l in rows 32 l .. 32 l + 31, row j of a band at
// polar angle pi j / 31 from +Y, column i at azimuth 2 pi i / 64 (longitude wraps), filled per frame with
// f_l(d) = s_l sum_m Y_lm(d) L_lm (prtkit.ldprt.evaluate.latlong_tables).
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
#define NC (LDPRT_ORDER * LDPRT_ORDER)
#define MAX_JOINTS 64

in vec3 position;
in vec3 normal;
in vec4 tangent;
in vec3 color;
in uvec4 joints;
in vec4 weights;
in vec3 ldprtAxis0;
in vec4 ldprtZh0_0;
in vec4 ldprtZh0_1;
#if LDPRT_LOBES > 1
in vec3 ldprtAxis1;
in vec4 ldprtZh1_0;
in vec4 ldprtZh1_1;
#endif
#if LDPRT_LOBES > 2
in vec3 ldprtAxis2;
in vec4 ldprtZh2_0;
in vec4 ldprtZh2_1;
#endif
#if LDPRT_LOBES > 3
in vec3 ldprtAxis3;
in vec4 ldprtZh3_0;
in vec4 ldprtZh3_1;
#endif

uniform mat4 uJoints[MAX_JOINTS];   // G_joint IBM_joint
uniform mat4 uViewProj;
uniform vec3 uL[NC];                // radiance SH of the light, RGB
uniform sampler2D uBands;
uniform float uAlbedoApart;         // 1.0: multiply by COLOR_0

out vec3 vRadiance;

const float PI = 3.14159265358979;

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

float zhAt(vec4 z0, vec4 z1, int l) { return l < 4 ? z0[l] : z1[l - 4]; }

vec3 bandLookup(vec3 d, int l) {
    float th = acos(clamp(d.y, -1.0, 1.0));
    float ph = atan(d.z, d.x);
    if (ph < 0.0) ph += 2.0 * PI;
    float fy = th / PI * 31.0, fx = ph / (2.0 * PI) * 64.0;
    int j0 = min(int(fy), 30), i0 = int(fx) % 64, i1 = (i0 + 1) % 64;
    float ty = fy - float(j0), tx = fx - floor(fx);
    int r = 32 * l + j0;
    vec3 a = mix(texelFetch(uBands, ivec2(i0, r), 0).rgb, texelFetch(uBands, ivec2(i1, r), 0).rgb, tx);
    vec3 b = mix(texelFetch(uBands, ivec2(i0, r + 1), 0).rgb, texelFetch(uBands, ivec2(i1, r + 1), 0).rgb, tx);
    return mix(a, b, ty);
}

vec3 lobe(vec3 axisWorld, vec4 z0, vec4 z1) {
    vec3 acc = vec3(0.0);
#if LDPRT_TABLE
    for (int l = 0; l < LDPRT_ORDER; ++l) acc += zhAt(z0, z1, l) * bandLookup(axisWorld, l);
#else
    float Y[NC];
    shEval(axisWorld, Y);
    for (int l = 0; l < LDPRT_ORDER; ++l) {
        vec3 band = vec3(0.0);
        for (int i = l * l; i < (l + 1) * (l + 1); ++i) band += Y[i] * uL[i];
        acc += zhAt(z0, z1, l) * sqrt(4.0 * PI / (2.0 * float(l) + 1.0)) * band;
    }
#endif
    return acc;
}

void main() {
    mat4 B = weights.x * uJoints[joints.x] + weights.y * uJoints[joints.y]
           + weights.z * uJoints[joints.z] + weights.w * uJoints[joints.w];
    mat3 A = mat3(B);
    vec3 n = normalize(transpose(inverse(A)) * normal);
    vec3 t = normalize(A * tangent.xyz);
    t = normalize(t - dot(t, n) * n);
    mat3 F = mat3(t, cross(n, t), n);
    vec3 L = lobe(normalize(F * ldprtAxis0), ldprtZh0_0, ldprtZh0_1);
#if LDPRT_LOBES > 1
    L += lobe(normalize(F * ldprtAxis1), ldprtZh1_0, ldprtZh1_1);
#endif
#if LDPRT_LOBES > 2
    L += lobe(normalize(F * ldprtAxis2), ldprtZh2_0, ldprtZh2_1);
#endif
#if LDPRT_LOBES > 3
    L += lobe(normalize(F * ldprtAxis3), ldprtZh3_0, ldprtZh3_1);
#endif
    vRadiance = mix(L, L * color, uAlbedoApart);
    gl_Position = uViewProj * (B * vec4(position, 1.0));
}
