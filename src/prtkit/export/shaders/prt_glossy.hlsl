// prtkit: glossy PRT from CPCA-compressed transfer matrices, per-vertex exit radiance toward the eye
// (docs/shaders.md). HLSL, shader model 5.0. The sums of prt_glossy.vert.glsl (and prtkit.render.glossy):
//
//   L_in[o] = (M_k l)_o + sum_j w_j (B_kj l)_o
//   L_o     = albedo sum_o DiffuseZH[l(o)] Y_o(n) L_in[o]  +  F sum_o LobeZH[b][l(o)] Y_o(R) L_in[o]
//
// MatrixConstants[(k (1 + N) + j) ORDER_OUT^2 + o] = (A_kj l)_o (RGB), computed on the CPU when the light changes
// (prtkit.export.shading.matrix_constants). Vertex layout from the .glb (PRTKIT_glossy_transfer): POSITION,
// NORMAL, COLOR_0, _PRT_CLUSTER, _PRT_LOBE, _PRT_WEIGHTS0.. (float4).
#ifndef ORDER_OUT
#define ORDER_OUT 6
#endif
#ifndef N
#define N 8
#endif
#ifndef MAX_LOBES
#define MAX_LOBES 8
#endif
#define NW (4 * ((N + 3) / 4))
#define NO (ORDER_OUT * ORDER_OUT)

cbuffer PerObject : register(b0)
{
    float4x4 World;
    float4x4 ViewProj;
    float4 Eye;                          // xyz: camera position, world space
    float4 DiffuseZH[ORDER_OUT];         // x used (cbuffer arrays pack one float per float4)
    float4 LobeZH[MAX_LOBES * ORDER_OUT];
    float4 LobeF0[MAX_LOBES];
};

StructuredBuffer<float4> MatrixConstants : register(t0);

struct VSIn
{
    float3 position : POSITION;
    float3 normal   : NORMAL;
    float3 albedo   : COLOR0;
    float  cluster  : TEXCOORD0;    // _PRT_CLUSTER
    float  lobe     : TEXCOORD1;    // _PRT_LOBE
    float4 w0       : TEXCOORD2;    // _PRT_WEIGHTS0
#if N > 4
    float4 w1       : TEXCOORD3;
#endif
#if N > 8
    float4 w2       : TEXCOORD4;
#endif
#if N > 12
    float4 w3       : TEXCOORD5;
#endif
};

struct VSOut
{
    float4 position : SV_Position;
    float3 radiance : COLOR0;
};

// Y_lm(d), l < ORDER_OUT, by the recurrence of prtkit.sh.basis (Sloan, JCGT 2013).
void ShEval(float3 d, out float Y[NO])
{
    float c = 1.0, s = 0.0, pmm = 0.28209479177387814;
    for (int m = 0; m < ORDER_OUT; ++m)
    {
        if (m > 0)
        {
            float cn = d.x * c - d.y * s;
            s = d.x * s + d.y * c;
            c = cn;
            pmm *= -sqrt((2.0 * m + 1.0) / (2.0 * m));
        }
        float k = (m == 0) ? 1.0 : 1.4142135623730951;
        float p2 = 0.0, p1 = 0.0;
        for (int l = m; l < ORDER_OUT; ++l)
        {
            float p;
            if (l == m) p = pmm;
            else if (l == m + 1) p = sqrt(2.0 * m + 3.0) * d.z * pmm;
            else
            {
                float fl = l, fm = m;
                float a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
                float b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) / (4.0 * (fl - 1.0) * (fl - 1.0) - 1.0));
                p = a * (d.z * p1 - b * p2);
            }
            p2 = p1; p1 = p;
            int base = l * l + l;
            if (m == 0) Y[base] = p;
            else { Y[base + m] = k * p * c; Y[base - m] = k * p * s; }
        }
    }
}

VSOut PRTGlossyVertexShader(VSIn v)
{
    float w[NW];
    w[0] = v.w0.x; w[1] = v.w0.y; w[2] = v.w0.z; w[3] = v.w0.w;
#if N > 4
    w[4] = v.w1.x; w[5] = v.w1.y; w[6] = v.w1.z; w[7] = v.w1.w;
#endif
#if N > 8
    w[8] = v.w2.x; w[9] = v.w2.y; w[10] = v.w2.z; w[11] = v.w2.w;
#endif
#if N > 12
    w[12] = v.w3.x; w[13] = v.w3.y; w[14] = v.w3.z; w[15] = v.w3.w;
#endif
    float4 pw = mul(World, float4(v.position, 1.0));
    float3 n = normalize(mul((float3x3)World, v.normal));
    float3 vv = normalize(Eye.xyz - pw.xyz);
    float nv = dot(n, vv);
    float3 R = normalize(2.0 * nv * n - vv);
    float Yn[NO], YR[NO];
    ShEval(n, Yn);
    ShEval(R, YR);
    int lobe = (int)(v.lobe + 0.5);
    uint base = (uint)(v.cluster + 0.5) * (1 + N) * NO;
    float3 d = 0, s = 0;
    for (int l = 0; l < ORDER_OUT; l++)
    {
        float cd = DiffuseZH[l].x, cs = LobeZH[lobe * ORDER_OUT + l].x;
        for (int o = l * l; o < (l + 1) * (l + 1); o++)
        {
            float3 Lin = MatrixConstants[base + o].rgb;                          // (M_k l)_o
            for (int j = 0; j < N; j++) Lin += w[j] * MatrixConstants[base + (1 + j) * NO + o].rgb;
            d += cd * Yn[o] * Lin;
            s += cs * YR[o] * Lin;
        }
    }
    float F0 = LobeF0[lobe].x;
    if (F0 > 0.0) s *= (F0 + (1.0 - F0) * pow(1.0 - saturate(nv), 5.0)) / F0;
    VSOut o;
    o.radiance = v.albedo * d + s;
    o.position = mul(ViewProj, pw);
    return o;
}

float4 PRTGlossyPixelShader(VSOut i) : SV_Target
{
    return float4(i.radiance, 1.0);   // linear radiance; tone map afterwards
}
