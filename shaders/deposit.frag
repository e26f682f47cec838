// The deposit shader (../shared/reference/deposit-shader-article.txt; formulas in DESIGN.md §4).
// Every deposit parameter comes per instance from the Instances buffer.
//
// Our reading where the article is ambiguous (as DESIGN.md §4):
//   cavity     = mix(1, CavityMap, sat(DepositThickness))   thin layers care less about crevices
//   NormalMask = sat(Mask * DepositThickness)               no deposit normal where no deposit
// Variants: DROP_SHADOW (the ShadowColor/ShadowWidth term).
#include "common.glsl"
#include "lighting.glsl"

layout(binding = 0) uniform sampler2D DiffuseMap;
layout(binding = 1) uniform sampler2D SpecularMap;
layout(binding = 2) uniform sampler2D NormalMap;
layout(binding = 3) uniform sampler2D CavityMap;
layout(binding = 4) uniform sampler2D DiffuseDetail;
layout(binding = 5) uniform sampler2D NormalDetail;
layout(binding = 6) uniform sampler2D DiffuseDeposit;
layout(binding = 7) uniform sampler2D NormalDeposit;
layout(binding = 8) uniform sampler2D SpecularDeposit;

in VsOut {
    vec3 worldPos;
    vec3 normal;
    vec4 tangent;
    vec2 uv;
    flat int instance;
} vi;

layout(location = 0) out vec4 outColor;

void main() {
    InstanceData I = instances[vi.instance];
    float DepositCoverage = I.coverage.x;
    float DepositTransition = I.coverage.y;
    float DepositThickness = I.coverage.z;
    float ShadowWidth = I.coverage.w;
    vec3 DepositDirection = I.direction.xyz;
    vec3 ShadowColor = I.shadowColor.rgb;
    float RimPower = I.shadowColor.w;
    float SpecularStrength = I.rimLight.w;
    float SpecularDepositStrength = I.rimLightDeposit.w;
    float Glossiness = I.gloss.x;
    float GlossinessDeposit = I.gloss.y;
    float DepositTiling = I.gloss.z;
    float NormalDepositStrength = I.gloss.w;
    float DetailTiling = I.tiling.x;

    mat3 TBN = tangentFrame(vi.normal, vi.tangent);
    vec2 uv = vi.uv;
    vec2 detailUv = uv * DetailTiling;

    // Base surface. "Compress" remaps the detail from [0,1] to [0.25,1.75] (overlay-like).
    float detail = 0.25 + 1.5 * texture(DiffuseDetail, detailUv).r;
    vec3 diffuse = texture(DiffuseMap, uv).rgb * detail;
    vec3 nMap = unpackNormal(texture(NormalMap, uv).rgb);
    vec3 nDetail = unpackNormal(texture(NormalDetail, detailUv).rgb);
    // "Whiteout" blend of the two tangent-space normals (detail on top of the base map).
    vec3 nBase = normalize(TBN * normalize(vec3(nMap.xy + nDetail.xy, nMap.z * nDetail.z)));

    // The three masks.
    float coverage = 2.0 * DepositCoverage - 1.0;
    float facing;
    if (I.direction.w < 0.5) {
        facing = dot(nBase, DepositDirection);
    } else {
        // The article's FAQ profile for wind-blown deposit.
        facing = pow(smoothstep(0.0, 1.0, (1.5 - length(nBase - DepositDirection)) / 1.5), 0.5);
    }
    float cavity = mix(1.0, texture(CavityMap, uv).r, sat(DepositThickness));
    float base = facing * cavity;
    float Mask = sat((base + coverage) * DepositTransition);
    float NormalMask = sat(Mask * DepositThickness);

    // Blending.
    vec2 dUv = uv * DepositTiling;
#ifdef DROP_SHADOW
    float ShadowMask = sat((base + coverage + ShadowWidth) * DepositTransition);
    vec3 shadowed = diffuse * mix(vec3(1.0), ShadowColor, ShadowMask);
#else
    float ShadowMask = 0.0;
    vec3 shadowed = diffuse;
#endif
    vec3 FinalDiffuse = mix(shadowed, texture(DiffuseDeposit, dUv).rgb, Mask);
    float FinalSpecStr = mix(SpecularStrength * texture(SpecularMap, uv).r,
                             SpecularDepositStrength * texture(SpecularDeposit, dUv).r, Mask);
    float FinalGloss = mix(Glossiness, GlossinessDeposit, Mask);
    vec3 nDep = unpackNormal(texture(NormalDeposit, dUv).rgb);
    nDep.xy *= NormalDepositStrength;
    vec3 FinalNormal = normalize(mix(nBase, TBN * nDep, NormalMask));  // as DESIGN.md §4: the scaled deposit normal, unnormalised, in the mix

    // Lighting: Phong with specular colour FinalDiffuse * FinalSpecStr, plus the rim light as
    // an emissive term.
    vec3 V = normalize(frame.cameraPos.xyz - vi.worldPos);
    vec3 color = phongLighting(FinalNormal, V, FinalDiffuse, FinalDiffuse * FinalSpecStr, FinalGloss,
                                sunShadow(vi.worldPos, vi.normal));
    float rim = pow(1.0 - sat(dot(FinalNormal, V)), RimPower);
    color += rim * FinalDiffuse * mix(I.rimLight.rgb, I.rimLightDeposit.rgb, Mask);

    int view = frame.options.x;
    if (view == 1) color = vec3(Mask, NormalMask, ShadowMask);
    else if (view == 2) color = nBase * 0.5 + 0.5;
    else if (view == 3) color = normalize(vi.normal) * 0.5 + 0.5;
    outColor = vec4(color, 1.0);
}
