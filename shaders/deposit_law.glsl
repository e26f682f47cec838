// The deposit law: the article's masks, blend and lighting as plain functions of their inputs,
// with no bindings, buffers or interface blocks, so that one file serves two shaders:
//   - shaders/deposit.frag (the renderer, GLSL 4.50 core), which reads the inputs from its
//     textures and the instance rows;
//   - the web page that `scree-export --web` writes (WebGL 2, GLSL ES 3.00), which fetches this
//     very file and compiles it after a small preamble (precision, and its own fetchDeposit()).
// Keep it to the GLSL ES 3.00 subset: no `layout`, no interface blocks, no double, no implicit
// int-to-float conversions (write 1.0, not 1), no `sat` from common.glsl. A shader that maps the
// deposit defines SCREE_DEPOSIT_MAPPING and fetchDeposit() (BasicPhong only takes the lighting).
// docs/ARCHITECTURE.md, "The deposit shader", has the formulas; the article's names are kept.
#ifndef SCREE_DEPOSIT_LAW
#define SCREE_DEPOSIT_LAW

float lawSat(float x) { return clamp(x, 0.0, 1.0); }

// Tangent-space normal from an RGB-encoded map (OpenGL convention, +Y green up).
vec3 unpackNormal(vec3 rgb) { return rgb * 2.0 - 1.0; }

// The tangent frame of a surface point: the tangent made orthogonal to the normal (any
// perpendicular when it is degenerate), the bitangent's sign from tangent.w.
mat3 tangentFrame(vec3 normal, vec4 tangent) {
    vec3 N = normalize(normal);
    vec3 T = tangent.xyz - N * dot(N, tangent.xyz);
    float tl = length(T);
    T = tl > 1e-6 ? T / tl : normalize(cross(abs(N.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0), N));
    vec3 B = cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);
    return mat3(T, B, N);
}

// One deposit texel: linear colour, specular (before SpecularDepositStrength), tangent-space normal.
struct DepositTexel {
    vec3 color;
    float specular;
    vec3 normal;
};
#ifdef SCREE_DEPOSIT_MAPPING  // a shader that shades the deposit (not BasicPhong) defines it, and:
// Each shader defines it: the deposit texture of preset layer `layer` at `st` (its colour already
// multiplied by DepositColor, its normal's xy by NormalDepositStrength).
DepositTexel fetchDeposit(vec2 st, float layer);

// The deposit normal's xy turned back by the texture rotation (cs: its cos, sin).
vec2 depositUnrotate(vec2 xy, vec2 cs) { return vec2(cs.x * xy.x + cs.y * xy.y, -cs.y * xy.x + cs.x * xy.y); }

// UV mapping: the article's, through the mesh's tangent frame (depositUv: the rotated, tiled,
// offset UV; cs: the rotation's cos, sin).
DepositTexel depositUvMapped(mat3 TBN, vec2 depositUv, float layer, vec2 cs) {
    DepositTexel d = fetchDeposit(depositUv, layer);
    d.normal = TBN * vec3(depositUnrotate(d.normal.xy, cs), d.normal.z);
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
// xform: DepositTiling x (cos, sin) of the rotation, then (cos, sin); offset: TextureOffset.
DepositTexel depositTriplanar(vec3 Ng, vec3 worldPos, vec4 xform, vec2 offset, float layer) {
    vec3 w = triplanarWeights(Ng);
    vec3 sgn = vec3(Ng.x < 0.0 ? -1.0 : 1.0, Ng.y < 0.0 ? -1.0 : 1.0, Ng.z < 0.0 ? -1.0 : 1.0);
    vec2 cs = xform.xy;
    vec2 pX = vec2(worldPos.z * sgn.x, worldPos.y), pY = vec2(worldPos.x * sgn.y, worldPos.z),
         pZ = vec2(-worldPos.x * sgn.z, worldPos.y);
    mat2 R = mat2(cs.x, cs.y, -cs.y, cs.x);  // rotation * tiling
    DepositTexel x = fetchDeposit(R * pX + offset, layer);
    DepositTexel y = fetchDeposit(R * pY + offset, layer);
    DepositTexel z = fetchDeposit(R * pZ + offset, layer);
    DepositTexel d;
    d.color = x.color * w.x + y.color * w.y + z.color * w.z;
    d.specular = x.specular * w.x + y.specular * w.y + z.specular * w.z;
    vec2 nx = depositUnrotate(x.normal.xy, xform.zw), ny = depositUnrotate(y.normal.xy, xform.zw),
         nz = depositUnrotate(z.normal.xy, xform.zw);
    nx.x *= sgn.x; ny.x *= sgn.y; nz.x *= -sgn.z;
    vec3 tx = vec3(nx + Ng.zy, abs(x.normal.z) * Ng.x);
    vec3 ty = vec3(ny + Ng.xz, abs(y.normal.z) * Ng.y);
    vec3 tz = vec3(nz + Ng.xy, abs(z.normal.z) * Ng.z);
    d.normal = normalize(tx.zyx * w.x + ty.xzy * w.y + tz.xyz * w.z);
    return d;
}

#endif  // SCREE_DEPOSIT_MAPPING

// The bare surface from its maps. "Compress" remaps the detail from [0,1] to [0.25,1.75]
// (overlay-like); the detail normal goes on top of the base map by the "whiteout" blend.
struct DepositSurface {
    vec3 diffuse;
    float specularMap;
    vec3 nBase;  // world space
    float cavityMap;
};
DepositSurface depositSurface(mat3 TBN, vec3 baseColor, float specularMap, vec3 nMap, float cavityMap, vec3 nDetail,
                              float detailMap) {
    DepositSurface s;
    s.diffuse = baseColor * (0.25 + 1.5 * detailMap);
    s.nBase = normalize(TBN * normalize(vec3(nMap.xy + nDetail.xy, nMap.z * nDetail.z)));
    s.specularMap = specularMap;
    s.cavityMap = cavityMap;
    return s;
}

// The parameters the masks read (the instance's, after the timeline and variation).
struct DepositMaskParams {
    float coverage, transition, thickness, shadowWidth, crevice, profile, line, lineBand;
    vec3 direction;  // normalised
};
struct DepositMasks {
    float mask, normalMask, shadowMask;
};
// The three masks. exposed: 1, or the shelter map's exposure (0 where the deposit cannot reach).
// dropShadow: whether the ShadowColor/ShadowWidth band is drawn (the DROP_SHADOW variant).
DepositMasks depositMasks(DepositSurface s, float worldY, float exposed, DepositMaskParams p, bool dropShadow) {
    // Below the deposit line (a snow line) the coverage fades to none over its band; with the
    // default line, far below, the factor is exactly 1.
    float lineFactor = lawSat((worldY - p.line) / p.lineBand);
    float coverage = 2.0 * (p.coverage * lineFactor) - 1.0;
    float facing;
    if (p.profile < 0.5) {
        facing = dot(s.nBase, p.direction);
    } else {
        // The article's FAQ profile for wind-blown deposit.
        facing = sqrt(smoothstep(0.0, 1.0, (1.5 - length(s.nBase - p.direction)) / 1.5));  // pow(x, 0.5)
    }
    float cavity = mix(1.0, s.cavityMap, lawSat(p.thickness));
    float base = facing * cavity + p.crevice * (1.0 - s.cavityMap);
    DepositMasks m;
    m.mask = lawSat((base + coverage) * p.transition) * exposed;
    m.normalMask = lawSat(m.mask * p.thickness);
    m.shadowMask = dropShadow ? lawSat((base + coverage + p.shadowWidth) * p.transition) * exposed : 0.0;
    return m;
}

// The lights, in linear radiance: the sun (towards it, normalised), the hemispherical ambient.
struct DepositLights {
    vec3 sunDirection, sunColor, skyColor, groundColor;
};
// Phong: shadow is the sun's visibility, it scales the sun's diffuse and specular terms.
vec3 lawPhong(DepositLights l, vec3 N, vec3 V, vec3 albedo, vec3 specularColor, float exponent, float shadow) {
    vec3 L = l.sunDirection;
    float ndl = max(dot(N, L), 0.0) * shadow;
    vec3 R = reflect(-L, N);
    // The ndl factor keeps the highlight from leaking onto faces turned away from the sun.
    float spec = pow(max(dot(R, V), 0.0), exponent) * min(ndl * 4.0, 1.0);
    vec3 ambient = mix(l.groundColor, l.skyColor, N.y * 0.5 + 0.5);
    return albedo * (l.sunColor * ndl + ambient) + specularColor * l.sunColor * spec;
}

struct DepositShadeParams {
    vec3 shadowColor;
    float specularStrength, specularDepositStrength, glossiness, glossinessDeposit, rimPower;
    vec3 rimLight, rimLightDeposit;
};
// Blending and lighting: the deposit over the bare surface by the masks, Phong with specular
// colour FinalDiffuse * FinalSpecStr, plus the rim light as an emissive term.
vec3 depositShade(DepositSurface s, DepositMasks m, DepositTexel dep, DepositShadeParams p, DepositLights l, vec3 V,
                  float sunVisibility) {
    vec3 shadowed = s.diffuse * mix(vec3(1.0), p.shadowColor, m.shadowMask);
    vec3 FinalDiffuse = mix(shadowed, dep.color, m.mask);
    float FinalSpecStr = mix(p.specularStrength * s.specularMap, p.specularDepositStrength * dep.specular, m.mask);
    float FinalGloss = mix(p.glossiness, p.glossinessDeposit, m.mask);
    vec3 FinalNormal = normalize(mix(s.nBase, dep.normal, m.normalMask));  // the scaled deposit normal, unnormalised, in the mix
    vec3 color = lawPhong(l, FinalNormal, V, FinalDiffuse, FinalDiffuse * FinalSpecStr, FinalGloss, sunVisibility);
    float rim = pow(1.0 - lawSat(dot(FinalNormal, V)), p.rimPower);
    return color + rim * FinalDiffuse * mix(p.rimLight, p.rimLightDeposit, m.mask);
}

#endif
