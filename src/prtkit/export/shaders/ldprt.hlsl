// LDPRT for HLSL (prtkit, docs/exports.md "LDPRT glTF"): skinning of the tangent frame and exit radiance of the
// zonal-harmonic lobes, full evaluation (LDPRT_TABLE 0, O(n^2) per lobe) or the light-specialised lat-long band
// table (LDPRT_TABLE 1, O(n) per lobe; layout as in ldprt.vert.glsl). Mono models, RGB light, prtkit SH
// convention (real orthonormal, Condon-Shortley phase, index l*l+l+m, +Y up).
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
static const float PI = 3.14159265358979;

cbuffer LdprtConstants : register(b0) {
    float4x4 uJoints[MAX_JOINTS];   // G_joint IBM_joint (column vectors: mul(M, v))
    float4x4 uViewProj;
    float4 uL[NC];                  // radiance SH of the light, rgb in .xyz
    float uAlbedoApart;
};
Texture2D<float4> uBands : register(t0);

struct VSIn {
    float3 position : POSITION;
    float3 normal : NORMAL;
    float4 tangent : TANGENT;
    float3 color : COLOR0;
    uint4 joints : BLENDINDICES;
    float4 weights : BLENDWEIGHT;
    float3 axis[LDPRT_LOBES] : LDPRT_AXIS;     // _LDPRT_AXIS{k}
    float4 zh0[LDPRT_LOBES] : LDPRT_ZH_A;      // _LDPRT_ZH{k}_C0_0
    float4 zh1[LDPRT_LOBES] : LDPRT_ZH_B;      // _LDPRT_ZH{k}_C0_1
};
struct VSOut { float4 pos : SV_Position; float3 radiance : COLOR0; };

void shEval(float3 d, out float Y[NC]) {
    float c = 1.0, s = 0.0, pmm = 0.28209479177387814;
    for (int m = 0; m < LDPRT_ORDER; ++m) {
        if (m > 0) {
            float cn = d.x * c - d.y * s;
            s = d.x * s + d.y * c;
            c = cn;
            pmm *= -sqrt((2.0 * m + 1.0) / (2.0 * m));
        }
        float k = (m == 0) ? 1.0 : sqrt(2.0);
        float p2 = pmm, p1 = 0.0;
        for (int l = m; l < LDPRT_ORDER; ++l) {
            float p;
            if (l == m) p = pmm;
            else if (l == m + 1) { p = sqrt(2.0 * m + 3.0) * d.z * pmm; p1 = p; }
            else {
                float a = sqrt((4.0 * l * l - 1.0) / (l * l - m * m));
                float b = sqrt(((l - 1.0) * (l - 1.0) - m * m) / (4.0 * (l - 1.0) * (l - 1.0) - 1.0));
                p = a * (d.z * p1 - b * p2);
                p2 = p1;
                p1 = p;
            }
            int base = l * l + l;
            if (m == 0) Y[base] = p;
            else { Y[base + m] = k * p * c; Y[base - m] = k * p * s; }
        }
    }
}

float zhAt(float4 z0, float4 z1, int l) { return l < 4 ? z0[l] : z1[l - 4]; }

float3 bandLookup(float3 d, int l) {
    float th = acos(clamp(d.y, -1.0, 1.0));
    float ph = atan2(d.z, d.x);
    if (ph < 0.0) ph += 2.0 * PI;
    float fy = th / PI * 31.0, fx = ph / (2.0 * PI) * 64.0;
    int j0 = min(int(fy), 30), i0 = int(fx) % 64, i1 = (i0 + 1) % 64;
    float ty = fy - j0, tx = fx - floor(fx);
    int r = 32 * l + j0;
    float3 a = lerp(uBands.Load(int3(i0, r, 0)).rgb, uBands.Load(int3(i1, r, 0)).rgb, tx);
    float3 b = lerp(uBands.Load(int3(i0, r + 1, 0)).rgb, uBands.Load(int3(i1, r + 1, 0)).rgb, tx);
    return lerp(a, b, ty);
}

float3 lobe(float3 a, float4 z0, float4 z1) {
    float3 acc = 0;
#if LDPRT_TABLE
    for (int l = 0; l < LDPRT_ORDER; ++l) acc += zhAt(z0, z1, l) * bandLookup(a, l);
#else
    float Y[NC];
    shEval(a, Y);
    for (int l = 0; l < LDPRT_ORDER; ++l) {
        float3 band = 0;
        for (int i = l * l; i < (l + 1) * (l + 1); ++i) band += Y[i] * uL[i].xyz;
        acc += zhAt(z0, z1, l) * sqrt(4.0 * PI / (2.0 * l + 1.0)) * band;
    }
#endif
    return acc;
}

VSOut main(VSIn v) {
    float4x4 B = v.weights.x * uJoints[v.joints.x] + v.weights.y * uJoints[v.joints.y]
               + v.weights.z * uJoints[v.joints.z] + v.weights.w * uJoints[v.joints.w];
    float3x3 A = (float3x3)B;
    // cofactor of A: normals stay orthogonal to skinned tangents
    float3 c0 = float3(A[0][0], A[1][0], A[2][0]), c1 = float3(A[0][1], A[1][1], A[2][1]),
           c2 = float3(A[0][2], A[1][2], A[2][2]);
    float3x3 cof = transpose(float3x3(cross(c1, c2), cross(c2, c0), cross(c0, c1)));
    float3 n = normalize(mul(cof, v.normal));
    float3 t = normalize(mul(A, v.tangent.xyz));
    t = normalize(t - dot(t, n) * n);
    float3 b = cross(n, t);
    float3 L = 0;
    [unroll] for (int k = 0; k < LDPRT_LOBES; ++k)
        L += lobe(normalize(t * v.axis[k].x + b * v.axis[k].y + n * v.axis[k].z), v.zh0[k], v.zh1[k]);
    VSOut o;
    o.radiance = lerp(L, L * v.color, uAlbedoApart);
    o.pos = mul(uViewProj, mul(B, float4(v.position, 1.0)));
    return o;
}
