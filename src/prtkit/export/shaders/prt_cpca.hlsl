// prtkit: CPCA-compressed PRT, per-vertex exit radiance (docs/shaders.md). HLSL, shader model 4.0+.
//
//   L_o = (M_k . L) + sum_j w_j (B_kj . L)          (Sloan, Hall, Hart, Snyder 2003; the talk's PRT shader)
//
// ClusterConstants holds, per cluster k, (1 + NW) float4 RGB constants computed on the CPU when the light
// changes: [k*(1+NW) + 0] = M_k . L, [k*(1+NW) + 1 + j] = B_kj . L (zero for j >= N).
// Vertex layout from the prtkit .glb: POSITION, COLOR_0 (albedo), _PRT_CLUSTER (float), _PRT_WEIGHTS0..
// (float4; for int16 .glb weights use DXGI_FORMAT_R16G16B16A16_SNORM, the scale is folded into the basis).
#ifndef NW
#define NW 8
#endif

cbuffer PerObject : register(b0)
{
    float4x4 WorldViewProj;
    float AlbedoMul;      // 1 when the bake keeps albedo apart, else 0
};

StructuredBuffer<float4> ClusterConstants : register(t0);

struct VSIn
{
    float3 position : POSITION;
    float3 albedo   : COLOR0;
    float  cluster  : TEXCOORD0;    // _PRT_CLUSTER
    float4 w0       : TEXCOORD1;    // _PRT_WEIGHTS0
#if NW > 4
    float4 w1       : TEXCOORD2;    // _PRT_WEIGHTS1
#endif
};

struct VSOut
{
    float4 position : SV_Position;
    float3 radiance : COLOR0;
};

VSOut PRTVertexShader(VSIn v)
{
    float w[NW];
    w[0] = v.w0.x; w[1] = v.w0.y; w[2] = v.w0.z; w[3] = v.w0.w;
#if NW > 4
    w[4] = v.w1.x; w[5] = v.w1.y; w[6] = v.w1.z; w[7] = v.w1.w;
#endif
    uint base = (uint)(v.cluster + 0.5) * (1 + NW);
    float3 c = ClusterConstants[base].rgb;                          // M_k . L
    [unroll] for (int j = 0; j < NW; j++)
        c += w[j] * ClusterConstants[base + 1 + j].rgb;             // w_j (B_kj . L)
    VSOut o;
    o.radiance = c * lerp(float3(1, 1, 1), v.albedo, AlbedoMul);
    o.position = mul(WorldViewProj, float4(v.position, 1.0));
    return o;
}

float4 PRTPixelShader(VSOut i) : SV_Target
{
    return float4(i.radiance, 1.0);   // linear radiance; tone map afterwards
}
