// One impostor texel: what the deposit shader needs of the surface (impostor.glsl).
#define IMPOSTOR_BAKE
#include "impostor.glsl"

in vec3 bPos;
in vec3 bNormal;
in vec4 bTangent;
in vec2 bUv;

layout(location = 0) out vec4 outPos;
layout(location = 1) out vec4 outFrame;
layout(location = 2) out vec2 outUv;

void main() {
    outPos = vec4(bPos, bTangent.w < 0.0 ? -1.0 : 1.0);
    outFrame = vec4(octEncode(normalize(bNormal)), octEncode(normalize(bTangent.xyz)));
    outUv = bUv;
}
