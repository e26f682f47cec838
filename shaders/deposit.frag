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
// Variants (compile-time defines, every combination is built by a test):
//   DROP_SHADOW   the ShadowColor/ShadowWidth term
//   MERGED        the article's four-texture packing: DiffuseMap.a = SpecularMap, NormalMap.a =
//                 CavityMap, NormalDetail.a = DiffuseDetail, NormalDeposit.a = grey DiffuseDeposit
//                 (colourised by packedColor; it also gives the deposit's specular)
//   MAPPING       0: UV mapping, 1: world-space triplanar, 2: chosen per instance (a branch)
//   SHELTER       the shelter maps (depth along each deposit direction)
//   SUN_SHADOWS   the sun's shadow map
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

// One deposit texel: linear colour, specular (before SpecularDepositStrength), tangent-space normal.
struct DepositTexel {
    vec3 color;
    float specular;
    vec3 normal;
};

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

// The deposit normal's xy turned back by the texture rotation (its texels are rotated).
vec2 unrotate(vec2 xy) {
    vec2 cs = P.depositXform.zw;
    return vec2(cs.x * xy.x + cs.y * xy.y, -cs.y * xy.x + cs.x * xy.y);
}

// UV mapping: the article's, through the mesh's tangent frame.
DepositTexel depositUv(mat3 TBN) {
    DepositTexel d = fetchDeposit(v.depositUv, P.presetLayer);
    d.normal = TBN * vec3(unrotate(d.normal.xy), d.normal.z);
    return d;
}

// World-space triplanar mapping: DepositTiling per metre, so the texel size is the same on a
// small rock, a huge one and the terrain, with no UV seams. Normals use the "whiteout" blend
// (Golus, "Normal Mapping for a Triplanar Shader", 2017) on the geometric normal.
// The blend weights of the three projections: |n|^k normalised, k = TRIPLANAR_SHARPNESS (4): a
// face at 45 degrees between two axes takes half of each, one at 30 degrees from an axis already
// 0.9 of that axis's projection (the blend spans about 30-60 degrees; k = 1 would blend from a few
// degrees on). README, "Presets": mapping.
const float TRIPLANAR_SHARPNESS = 4.0;
vec3 triplanarWeights(vec3 Ng) {
    vec3 w = pow(abs(Ng), vec3(TRIPLANAR_SHARPNESS));
    return w / (w.x + w.y + w.z);
}
DepositTexel depositTriplanar(vec3 Ng) {
    vec3 w = triplanarWeights(Ng);
    vec3 sgn = vec3(Ng.x < 0.0 ? -1.0 : 1.0, Ng.y < 0.0 ? -1.0 : 1.0, Ng.z < 0.0 ? -1.0 : 1.0);
    float scale = length(P.depositXform.xy);
    vec2 cs = P.depositXform.xy;
    vec2 pX = vec2(v.worldPos.z * sgn.x, v.worldPos.y), pY = vec2(v.worldPos.x * sgn.y, v.worldPos.z),
         pZ = vec2(-v.worldPos.x * sgn.z, v.worldPos.y);
    mat2 R = mat2(cs.x, cs.y, -cs.y, cs.x);  // rotation * tiling
    float layer = P.presetLayer;
    DepositTexel x = fetchDeposit(R * pX + P.textureOffset, layer);
    DepositTexel y = fetchDeposit(R * pY + P.textureOffset, layer);
    DepositTexel z = fetchDeposit(R * pZ + P.textureOffset, layer);
    DepositTexel d;
    d.color = x.color * w.x + y.color * w.y + z.color * w.z;
    d.specular = x.specular * w.x + y.specular * w.y + z.specular * w.z;
    vec2 nx = unrotate(x.normal.xy), ny = unrotate(y.normal.xy), nz = unrotate(z.normal.xy);
    nx.x *= sgn.x; ny.x *= sgn.y; nz.x *= -sgn.z;
    vec3 tx = vec3(nx + Ng.zy, abs(x.normal.z) * Ng.x);
    vec3 ty = vec3(ny + Ng.xz, abs(y.normal.z) * Ng.y);
    vec3 tz = vec3(nz + Ng.xy, abs(z.normal.z) * Ng.z);
    d.normal = normalize(tx.zyx * w.x + ty.xzy * w.y + tz.xyz * w.z);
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
    float DepositCoverage = P.coverage;
    float DepositTransition = P.transition;
    float DepositThickness = P.thickness;
    float ShadowWidth = P.shadowWidth;
    vec3 DepositDirection = P.direction;
    vec3 ShadowColor = P.shadowColor;
    float RimPower = P.rimPower;
    float SpecularStrength = P.specularStrength;
    float SpecularDepositStrength = P.specularDepositStrength;
    float Glossiness = P.glossiness;
    float GlossinessDeposit = P.glossinessDeposit;
    float Crevice = P.crevice;

    mat3 TBN = tangentFrame(v.normal, v.tangent);

    // Base surface. "Compress" remaps the detail from [0,1] to [0.25,1.75] (overlay-like).
#ifdef MERGED
    vec4 tDiffuse = texture(DiffuseMap, v.uv);
    vec4 tNormal = texture(NormalMap, v.uv);
    vec4 tDetail = texture(NormalDetail, v.detailUv);
    vec3 baseColor = tDiffuse.rgb;
    float specularMap = tDiffuse.a;
    vec3 nMap = unpackNormal(tNormal.rgb);
    float cavityMap = tNormal.a;
    vec3 nDetail = unpackNormal(tDetail.rgb);
    float detailMap = tDetail.a;
#else
    vec3 baseColor = texture(DiffuseMap, v.uv).rgb;
    float specularMap = texture(SpecularMap, v.uv).r;
    vec3 nMap = unpackNormal(texture(NormalMap, v.uv).rgb);
    float cavityMap = texture(CavityMap, v.uv).r;
    vec3 nDetail = unpackNormal(texture(NormalDetail, v.detailUv).rgb);
    float detailMap = texture(DiffuseDetail, v.detailUv).r;
#endif
    vec3 diffuse = baseColor * (0.25 + 1.5 * detailMap);
    // "Whiteout" blend of the two tangent-space normals (detail on top of the base map).
    vec3 nBase = normalize(TBN * normalize(vec3(nMap.xy + nDetail.xy, nMap.z * nDetail.z)));

    // The three masks.
    // Below the deposit line (a snow line) the coverage fades to none over its band; with the
    // default line, far below, the factor is exactly 1.
    float lineFactor = sat((v.worldPos.y - P.line) / P.lineBand);
    float coverage = 2.0 * (DepositCoverage * lineFactor) - 1.0;
    float facing;
    if (P.profile < 0.5) {
        facing = dot(nBase, DepositDirection);
    } else {
        // The article's FAQ profile for wind-blown deposit.
        facing = sqrt(smoothstep(0.0, 1.0, (1.5 - length(nBase - DepositDirection)) / 1.5));  // pow(x, 0.5)
    }
    float cavity = mix(1.0, cavityMap, sat(DepositThickness));
    float base = facing * cavity + Crevice * (1.0 - cavityMap);
#ifdef SHELTER
    float exposed = exposure(TBN[2]);
#else
    float exposed = 1.0;
#endif
    float Mask = sat((base + coverage) * DepositTransition) * exposed;
    float NormalMask = sat(Mask * DepositThickness);

    // The deposit's texel.
#if MAPPING == 0
    DepositTexel dep = depositUv(TBN);
#elif MAPPING == 1
    DepositTexel dep = depositTriplanar(TBN[2]);
#else
    DepositTexel dep;
    if (P.mapping > 0.5) dep = depositTriplanar(TBN[2]);
    else dep = depositUv(TBN);
#endif

    // Blending.
#ifdef DROP_SHADOW
    float ShadowMask = sat((base + coverage + ShadowWidth) * DepositTransition) * exposed;
    vec3 shadowed = diffuse * mix(vec3(1.0), ShadowColor, ShadowMask);
#else
    float ShadowMask = 0.0;
    vec3 shadowed = diffuse;
#endif
    vec3 FinalDiffuse = mix(shadowed, dep.color, Mask);
    float FinalSpecStr = mix(SpecularStrength * specularMap, SpecularDepositStrength * dep.specular, Mask);
    float FinalGloss = mix(Glossiness, GlossinessDeposit, Mask);
    vec3 FinalNormal = normalize(mix(nBase, dep.normal, NormalMask));  // the scaled deposit normal, unnormalised, in the mix

    // Lighting: Phong with specular colour FinalDiffuse * FinalSpecStr, plus the rim light as
    // an emissive term.
    vec3 V = normalize(frame.cameraPos.xyz - v.worldPos);
    vec3 color = phongLighting(FinalNormal, V, FinalDiffuse, FinalDiffuse * FinalSpecStr, FinalGloss,
                               sunShadow(v.worldPos, v.normal));
    float rim = pow(1.0 - sat(dot(FinalNormal, V)), RimPower);
    color += rim * FinalDiffuse * mix(P.rimLight, P.rimLightDeposit, Mask);

    int view = frame.options.x;
    if (view == 1) color = vec3(Mask, NormalMask, ShadowMask);
    else if (view == 2) color = nBase * 0.5 + 0.5;
    else if (view == 3) color = normalize(v.normal) * 0.5 + 0.5;
    else if (view == 4) color = instanceColor(v.instance);
    else if (view == 5) color = triplanarWeights(TBN[2]);
    outColor = vec4(color, 1.0);
}
