// Instanced mesh vertex shader: one draw per LOD for all visible instances of a mesh; the draw's
// range of the Visible list names the instances, whose transform and deposit parameters come from
// the Instances buffer. DEPTH_ONLY: the sun shadow and shelter passes (uDepthViewProj). PICK: the
// id pass (the instance index, flat, to pick.frag).
#extension GL_ARB_shader_draw_parameters : enable
#define SCREE_VERTEX
#ifdef GL_ARB_shader_draw_parameters
#define SCREE_BASE_INSTANCE gl_BaseInstanceARB  // the GPU cull's indirect draws (engine/render/GpuCull.h)
#else
#define SCREE_BASE_INSTANCE 0
#endif
#include "common.glsl"
#include "varyings.glsl"

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv;

uniform int uVisibleBase;
uniform mat4 uDepthViewProj;

void main() {
    uint entry = visible[uVisibleBase + SCREE_BASE_INSTANCE + gl_InstanceID];
    int index = visibleRow(entry);
    mat4 model = instanceModel(index);
    vec4 world = model * vec4(aPosition, 1.0);
#if defined(DEPTH_ONLY)
    gl_Position = uDepthViewProj * world;
#elif defined(PICK)
    v.instance = index;
    v.fade = meshShare(entry, model);
    gl_Position = frame.viewProj * world;
#else
    v.worldPos = world.xyz;
    v.normal = instanceNormalMatrix(index) * aNormal;
    v.tangent = vec4(mat3(model) * aTangent.xyz, aTangent.w);
    writeInstanceVaryings(index, aUv);
    v.fade = meshShare(entry, model);
    gl_Position = frame.viewProj * world;
#endif
}
