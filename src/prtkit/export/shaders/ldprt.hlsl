// LDPRT for HLSL (prtkit, docs/exports.md "LDPRT glTF"): skinning of the tangent frame and exit radiance of the
// zonal-harmonic lobes, full evaluation (LDPRT_TABLE 0, O(n^2) per lobe) or the light-specialised band table
// (O(n) per lobe): 64x32 lat-long (LDPRT_TABLE 1) or 16x16 cube with borders (LDPRT_TABLE 2); layouts as in
// ldprt.vert.glsl. Mono or RGB models (LDPRT_CHANNELS),
// explicit linears or not (LDPRT_LINEAR), RGB light, prtkit SH convention (real orthonormal, Condon-Shortley
// phase, index l*l+l+m, +Y up). The per-vertex ZH and linears come from the buffer uCoef, NT float4 a vertex in
// the order of ldprt.vert.glsl (prtkit.export.gltf_ldprt.coefficient_texels), indexed by SV_VertexID.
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
#define NC (LDPRT_ORDER * LDPRT_ORDER)
#define NJ ((LDPRT_ORDER + 3) / 4)
#define NT (LDPRT_LOBES * LDPRT_CHANNELS * NJ + LDPRT_LINEAR * LDPRT_CHANNELS)
#define MAX_JOINTS 64
static const float PI = 3.14159265358979;

cbuffer LdprtConstants : register(b0) {
    float4x4 uJoints[MAX_JOINTS];   // G_joint IBM_joint (column vectors: mul(M, v))
    float4x4 uViewProj;
    float4 uL[NC];                  // radiance SH of the light, rgb in .xyz
    float uAlbedoApart;
};
Texture2D<float4> uBands : register(t0);
Buffer<float4> uCoef : register(t1);

struct VSIn {
    float3 position : POSITION;
    float3 normal : NORMAL;
    float4 tangent : TANGENT;
    float3 color : COLOR0;
    uint4 joints : BLENDINDICES;
    float4 weights : BLENDWEIGHT;
    float3 axis[LDPRT_LOBES] : LDPRT_AXIS;     // _LDPRT_AXIS{k}
    uint id : SV_VertexID;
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

// z_l of lobe k for the three colour channels (a mono model's one channel for all three).
float3 zhAt(uint base, int k, int l) {
    int j = l / 4, e = l - 4 * j;
#if LDPRT_CHANNELS == 3
    return float3(uCoef[base + (3 * k) * NJ + j][e], uCoef[base + (3 * k + 1) * NJ + j][e],
                  uCoef[base + (3 * k + 2) * NJ + j][e]);
#else
    return uCoef[base + k * NJ + j][e];
#endif
}

// Explicit linears of channel ch: t_00 L_00 plus band 1 turned as the vector (-t_11, -t_1-1, t_10).
float linearTerm(float3 t, float3 b, float3 n, float4 c, int ch) {
    float3 w = t * -c.w + b * -c.y + n * c.z;
    return c.x * uL[0][ch] - w.y * uL[1][ch] + w.z * uL[2][ch] - w.x * uL[3][ch];
}

// The four texels and weights of a bilinear lookup of d in band 0 of the table; band l adds l * rs rows
// (computed once per lobe, as in ldprt.vert.glsl).
struct Taps { int c0, c1, r0, rs; float tx, ty; };

#if LDPRT_TABLE == 2
Taps tableTaps(float3 d) {
    float3 q = abs(d);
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
    Taps p = { i0, i0 + 1, f * 18 + j0, 6 * 18, fx - i0, fy - j0 };
    return p;
}
#else
Taps tableTaps(float3 d) {
    float th = acos(clamp(d.y, -1.0, 1.0));
    float ph = atan2(d.z, d.x);
    if (ph < 0.0) ph += 2.0 * PI;
    float fy = th / PI * 31.0, fx = ph / (2.0 * PI) * 64.0;
    int j0 = min(int(fy), 30), i0 = int(fx) % 64;
    Taps p = { i0, (i0 + 1) % 64, j0, 32, fx - floor(fx), fy - j0 };
    return p;
}
#endif

float3 bandAt(Taps p, int l) {
    int r = p.r0 + l * p.rs;
    float3 a = lerp(uBands.Load(int3(p.c0, r, 0)).rgb, uBands.Load(int3(p.c1, r, 0)).rgb, p.tx);
    float3 b = lerp(uBands.Load(int3(p.c0, r + 1, 0)).rgb, uBands.Load(int3(p.c1, r + 1, 0)).rgb, p.tx);
    return lerp(a, b, p.ty);
}

float3 lobe(float3 a, uint base, int k) {
    float3 acc = 0;
#if LDPRT_TABLE
    Taps p = tableTaps(a);
    for (int l = 0; l < LDPRT_ORDER; ++l) acc += zhAt(base, k, l) * bandAt(p, l);
#else
    float Y[NC];
    shEval(a, Y);
    for (int l = 0; l < LDPRT_ORDER; ++l) {
        float3 band = 0;
        for (int i = l * l; i < (l + 1) * (l + 1); ++i) band += Y[i] * uL[i].xyz;
        acc += zhAt(base, k, l) * sqrt(4.0 * PI / (2.0 * l + 1.0)) * band;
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
    uint base = v.id * NT;
    float3 L = 0;
    [unroll] for (int k = 0; k < LDPRT_LOBES; ++k)
        L += lobe(normalize(t * v.axis[k].x + b * v.axis[k].y + n * v.axis[k].z), base, k);
#if LDPRT_LINEAR
    uint lin = base + LDPRT_LOBES * LDPRT_CHANNELS * NJ;
    [unroll] for (int ch = 0; ch < 3; ++ch)
        L[ch] += linearTerm(t, b, n, uCoef[lin + (LDPRT_CHANNELS == 3 ? ch : 0)], ch);
#endif
    VSOut o;
    o.radiance = lerp(L, L * v.color, uAlbedoApart);
    o.pos = mul(uViewProj, mul(B, float4(v.position, 1.0)));
    return o;
}
