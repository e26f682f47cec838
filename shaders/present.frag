// Present: a linear render, times the exposure, through the tone curve (render/Output.cpp's
// ACES fit, the same numbers), into an sRGB target (the hardware encodes on write).
layout(binding = 0) uniform sampler2D uLinear;
uniform float uExposure;
uniform int uTonemap;  // 1: ACES (Narkowicz 2015), 0: none
in vec2 vUv;
layout(location = 0) out vec4 outColor;

vec3 aces(vec3 v) {
    v = max(v, vec3(0.0)) * 0.6;
    return clamp((v * (2.51 * v + 0.03)) / (v * (2.43 * v + 0.59) + 0.14), 0.0, 1.0);
}

void main() {
    vec3 c = texture(uLinear, vUv).rgb * uExposure;
    if (uTonemap == 1) c = aces(c);
    outColor = vec4(clamp(c, 0.0, 1.0), 1.0);
}
