// Lighting shared by BasicPhong and the deposit shader: one directional sun (Phong), a
// hemispherical sky/ground ambient term. All in linear space.
#pragma once
#include "deposit_law.glsl"

layout(binding = 11) uniform sampler2DShadow SunShadowMap;

// Sun visibility in [0,1] from the shadow map: the lookup point is pushed along the geometric
// normal (normal-offset shadows) and filtered with four bilinear compare taps (a 3x3-texel PCF).
// Variant SUN_SHADOWS (a compile-time switch: a uniform branch still costs llvmpipe the taps).
float sunShadow(vec3 worldPos, vec3 geometricNormal) {
#ifndef SUN_SHADOWS
    return 1.0;
#else
    vec3 Ng = normalize(geometricNormal);
    float ndl = dot(Ng, frame.sunDirection.xyz);
    vec3 p = worldPos + Ng * frame.shadowParams.y * (1.0 - 0.5 * sat(ndl));
    vec4 c = frame.shadowViewProj * vec4(p, 1.0);
    vec3 s = c.xyz / c.w * 0.5 + 0.5;
    if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0))) || s.z > 1.0) return 1.0;
    float r = frame.shadowParams.x * frame.shadowParams.w;
    float z = s.z - frame.shadowParams.z;
    float v = texture(SunShadowMap, vec3(s.xy + vec2(-r, -r), z));
    v += texture(SunShadowMap, vec3(s.xy + vec2(r, -r), z));
    v += texture(SunShadowMap, vec3(s.xy + vec2(-r, r), z));
    v += texture(SunShadowMap, vec3(s.xy + vec2(r, r), z));
    return v * 0.25;
#endif
}

// The frame's lights for the shared law (deposit_law.glsl).
DepositLights frameLights() {
    return DepositLights(frame.sunDirection.xyz, frame.sunColor.rgb, frame.skyColor.rgb, frame.groundColor.rgb);
}

// shadow: the sun's visibility (sunShadow), scales the sun's diffuse and specular terms.
vec3 phongLighting(vec3 N, vec3 V, vec3 albedo, vec3 specularColor, float exponent, float shadow) {
    return lawPhong(frameLights(), N, V, albedo, specularColor, exponent, shadow);
}
