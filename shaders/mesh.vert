// Instanced mesh vertex shader: one draw for all instances of a mesh; each instance's transform
// and deposit parameters come from the Instances buffer.
#include "common.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv;

uniform int uInstanceBase;

out VsOut {
    vec3 worldPos;
    vec3 normal;
    vec4 tangent;
    vec2 uv;
    flat int instance;
} vo;

void main() {
    int index = uInstanceBase + gl_InstanceID;
    mat4 model = instances[index].model;
    vec4 world = model * vec4(aPosition, 1.0);
    vo.worldPos = world.xyz;
    vo.normal = mat3(instances[index].normalMatrix) * aNormal;
    vo.tangent = vec4(mat3(model) * aTangent.xyz, aTangent.w);
    vo.uv = aUv;
    vo.instance = index;
    gl_Position = frame.viewProj * world;
}
