// The deposit shader (the article: docs/ARCHITECTURE.md, "The deposit shader", has its formulas).
// Every parameter comes per instance, as flat varyings or (PIXEL_PARAMS, the coarsest rocks) read
// per pixel, through P (varyings.glsl); the deposit textures of
// every preset are layers of texture arrays, so one draw covers instances of any preset.
//
// Our reading where the article is ambiguous:
//   cavity     = mix(1, CavityMap, sat(DepositThickness))   thin layers care less about crevices
//   NormalMask = sat(Mask * DepositThickness)               no deposit normal where no deposit
// Beyond the article:
//   base      += Crevice * (1 - CavityMap)                  deposit that gathers in crevices (moss)
//   Mask, ShadowMask *= exposure                            SHELTER: none where the deposit cannot reach
//   DiffuseDeposit *= DepositColor                          per-instance tint (hue/value variation)
//
// The law itself (masks, blend, lighting) is in deposit_law.glsl, shared with the web page that
// scree-export --web writes; lighting.glsl includes it.
//
// Variants (compile-time defines, every combination is built by a test):
//   DROP_SHADOW   the ShadowColor/ShadowWidth term
//   MERGED        the article's four-texture packing: DiffuseMap.a = SpecularMap, NormalMap.a =
//                 CavityMap, NormalDetail.a = DiffuseDetail, NormalDeposit.a = grey DiffuseDeposit
//                 (colourised by packedColor; it also gives the deposit's specular)
//   MAPPING       0: UV mapping, 1: world-space triplanar, 2: chosen per instance (a branch)
//   SHELTER       the shelter maps (depth along each deposit direction)
//   SUN_SHADOWS   the sun's shadow map
#define SCREE_DEPOSIT_MAPPING
#include "common.glsl"
#include "varyings.glsl"
#include "lighting.glsl"

#ifndef MAPPING
#define MAPPING 0
#endif

#ifdef MERGED
layout(binding = 0) uniform sampler2D DiffuseMap;    // rgb diffuse, a SpecularMap
layout(binding = 2) uniform sampler2D NormalMap;     // rgb normal, a CavityMap
layout(binding = 5) uniform sampler2D NormalDetail;  // rgb detail normal, a DiffuseDetail
layout(binding = 8) uniform sampler2DArray PackedDeposit;  // rgb NormalDeposit, a grey DiffuseDeposit
#else
layout(binding = 0) uniform sampler2D DiffuseMap;
layout(binding = 1) uniform sampler2D SpecularMap;
layout(binding = 2) uniform sampler2D NormalMap;
layout(binding = 3) uniform sampler2D CavityMap;
layout(binding = 4) uniform sampler2D DiffuseDetail;
layout(binding = 5) uniform sampler2D NormalDetail;
layout(binding = 6) uniform sampler2DArray DiffuseDeposit;  // rgb DiffuseDeposit, a SpecularDeposit
layout(binding = 7) uniform sampler2DArray NormalDeposit;
#endif
#ifdef SHELTER
layout(binding = 12) uniform sampler2DArrayShadow ShelterMaps;
#endif

layout(location = 0) out vec4 outColor;

// The deposit law (masks, blend, lighting) is shared with the web page: deposit_law.glsl.
DepositTexel fetchDeposit(vec2 st, float layer) {
    DepositTexel d;
#ifdef MERGED
    vec4 p = texture(PackedDeposit, vec3(st, layer));
    d.color = p.a * P.packedColor;
    d.specular = p.a;
    d.normal = unpackNormal(p.rgb);
#else
    vec4 c = texture(DiffuseDeposit, vec3(st, layer));
    d.color = c.rgb * P.depositColor;
    d.specular = c.a;
    d.normal = unpackNormal(texture(NormalDeposit, vec3(st, layer)).rgb);
#endif
    d.normal.xy *= P.normalDepositStrength;
    return d;
}

#ifdef SHELTER
// Exposure to the deposit in [0,1]: 0 where the shelter map (depth seen from the deposit
// direction) has something between the surface and the sky along that direction. Normal offset
// and a bias keep surfaces from sheltering themselves; four bilinear compare taps give the soft
// edge (about three shelter-map texels wide).
float exposure(vec3 Ng) {
    int map = int(P.shelterMap);
    if (map < 0) return 1.0;
    vec4 prm = frame.shelterParams[map];
    vec3 p = v.worldPos + Ng * prm.y;
    vec3 s = (frame.shelterViewProj[map] * vec4(p, 1.0)).xyz * 0.5 + 0.5;
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0))) || s.z > 1.0) return 1.0;
    float r = prm.x * 0.75, z = s.z - prm.z;
    float e = texture(ShelterMaps, vec4(s.xy + vec2(-r, -r), float(map), z));
    e += texture(ShelterMaps, vec4(s.xy + vec2(r, -r), float(map), z));
    e += texture(ShelterMaps, vec4(s.xy + vec2(-r, r), float(map), z));
    e += texture(ShelterMaps, vec4(s.xy + vec2(r, r), float(map), z));
    return mix(1.0, e * 0.25, P.shelter);
}
#endif

void main() {
    loadInstanceParams();
    mat3 TBN = tangentFrame(v.normal, v.tangent);

    // The bare surface.
#ifdef MERGED
    vec4 tDiffuse = texture(DiffuseMap, v.uv);
    vec4 tNormal = texture(NormalMap, v.uv);
    vec4 tDetail = texture(NormalDetail, v.detailUv);
    DepositSurface S = depositSurface(TBN, tDiffuse.rgb, tDiffuse.a, unpackNormal(tNormal.rgb), tNormal.a,
                                      unpackNormal(tDetail.rgb), tDetail.a);
#else
    DepositSurface S = depositSurface(TBN, texture(DiffuseMap, v.uv).rgb, texture(SpecularMap, v.uv).r,
                                      unpackNormal(texture(NormalMap, v.uv).rgb), texture(CavityMap, v.uv).r,
                                      unpackNormal(texture(NormalDetail, v.detailUv).rgb),
                                      texture(DiffuseDetail, v.detailUv).r);
#endif

    // The three masks.
#ifdef SHELTER
    float exposed = exposure(TBN[2]);
#else
    float exposed = 1.0;
#endif
#ifdef DROP_SHADOW
    const bool dropShadow = true;
#else
    const bool dropShadow = false;
#endif
    DepositMasks M = depositMasks(S, v.worldPos.y, exposed,
                                  DepositMaskParams(P.coverage, P.transition, P.thickness, P.shadowWidth, P.crevice,
                                                    P.profile, P.line, P.lineBand, P.direction),
                                  dropShadow);

    // The deposit's texel.
#if MAPPING == 0
    DepositTexel dep = depositUvMapped(TBN, v.depositUv, P.presetLayer, P.depositXform.zw);
#elif MAPPING == 1
    DepositTexel dep = depositTriplanar(TBN[2], v.worldPos, P.depositXform, P.textureOffset, P.presetLayer);
#else
    DepositTexel dep;
    if (P.mapping > 0.5) dep = depositTriplanar(TBN[2], v.worldPos, P.depositXform, P.textureOffset, P.presetLayer);
    else dep = depositUvMapped(TBN, v.depositUv, P.presetLayer, P.depositXform.zw);
#endif

    // Blending and lighting.
    vec3 V = normalize(frame.cameraPos.xyz - v.worldPos);
    vec3 color = depositShade(S, M, dep,
                              DepositShadeParams(P.shadowColor, P.specularStrength, P.specularDepositStrength, P.glossiness,
                                                 P.glossinessDeposit, P.rimPower, P.rimLight, P.rimLightDeposit),
                              frameLights(), V, sunShadow(v.worldPos, v.normal));

    int view = frame.options.x;
    if (view == 1) color = vec3(M.mask, M.normalMask, M.shadowMask);
    else if (view == 2) color = S.nBase * 0.5 + 0.5;
    else if (view == 3) color = normalize(v.normal) * 0.5 + 0.5;
    else if (view == 4) color = instanceColor(v.instance);
    else if (view == 5) color = triplanarWeights(TBN[2]);
    outColor = vec4(color, 1.0);
}
