// Bakes one frame of an impostor atlas (impostor.glsl): the mesh seen along the frame's
// direction, orthographic over its bounding sphere, into the frame's tile (the viewport).
#define SCREE_VERTEX
#define IMPOSTOR_BAKE
#include "impostor.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv;

uniform ivec2 uFrame;

out vec3 bPos;
out vec3 bNormal;
out vec4 bTangent;
out vec2 bUv;

void main() {
    vec3 d = impostorFrameDir(uFrame), right, up;
    impostorBasis(d, right, up);
    vec3 q = aPosition / uImpostorRadius;
    bPos = q;
    bNormal = aNormal;
    bTangent = aTangent;
    bUv = aUv;
    gl_Position = vec4(dot(q, right), dot(q, up), -dot(q, d), 1.0);
}
