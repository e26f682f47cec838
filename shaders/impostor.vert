// Impostor billboards (impostor.glsl): one quad per instance (4 vertices, a strip), facing the
// eye (or against the depth map's direction), large enough to cover the rock's bounding sphere
// in perspective, and no more than its frame's covered rectangle can reach. Each pixel then
// traces its ray in mesh space through the frame nearest the direction the rock is seen from.
#extension GL_ARB_shader_draw_parameters : enable
#define SCREE_VERTEX
#ifdef GL_ARB_shader_draw_parameters
#define SCREE_BASE_INSTANCE gl_BaseInstanceARB  // the GPU cull's indirect draws (engine/render/GpuCull.h)
#else
#define SCREE_BASE_INSTANCE 0
#endif
#include "common.glsl"
#include "impostor.glsl"

uniform int uVisibleBase;
layout(binding = 16) uniform sampler2D ImpostorBounds;  // per frame: the rectangle its rock covers (Impostors.h)

out ImpostorVs {
    vec3 objPos;
    flat vec3 objEye;
    flat vec3 objDir;
    flat int instance;
    flat ivec2 frameCell;
    flat ivec2 steps;
    flat float fade;
} iv;

void main() {
    uint entry = visible[uVisibleBase + SCREE_BASE_INSTANCE + gl_InstanceID];
    int index = visibleRow(entry);
    mat4 model = instanceModel(index);
    mat4 inv = inverse(model);
    vec3 c = model[3].xyz;
    float s = max(length(model[0].xyz), max(length(model[1].xyz), length(model[2].xyz)));
    float R = uImpostorRadius * s;
    bool perspective = uRaySource.w > 0.5;
    vec3 toViewer = perspective ? uRaySource.xyz - c : -uRaySource.xyz;
    float dist = max(length(toViewer), 1e-6);
    vec3 f = toViewer / dist, right, up;
    impostorBasis(f, right, up);
    // The quad touches the sphere's front, so every surface point lies behind it (the fragment
    // shaders declare depth_greater: the depth test can run before them); it covers the sphere's
    // silhouette there: (d - R) R / sqrt(d^2 - R^2) in perspective.
    float front = perspective ? min(R, 0.99 * dist) : R;
    float extent = perspective ? (dist - front) * R / sqrt(max(dist * dist - R * R, 1e-4 * dist * dist)) : R;
    extent *= 1.01;
    iv.objEye = perspective ? (inv * vec4(uRaySource.xyz, 1.0)).xyz : vec3(0.0);
    iv.objDir = perspective ? vec3(0.0) : normalize((inv * vec4(uRaySource.xyz, 0.0)).xyz);
    iv.frameCell = impostorFrameOf(perspective ? iv.objEye : -iv.objDir);
    // Only the part of the sphere's square that a ray hitting the rock can cross: every surface
    // point the trace finds lies in the frame's covered rectangle (right, up) and within the
    // radius along the frame's direction; that box's eight corners, projected from the eye (or
    // along the rays) onto the quad's plane, bound the pixels that can hit. Fewer fragments, each
    // a trace: 27 % fewer on the large level's view, 9 % on the bench's 100 000 rocks.
    vec2 lo = vec2(-extent), hi = vec2(extent);
    vec4 rect = texelFetch(ImpostorBounds, iv.frameCell, 0);
    vec3 plane = c + f * front;
#ifdef PICK
    // (Not for picking: its few pixels cost less than the fit's vertex work, 12 ms a click on
    // the 100 000-rock level.)
    if (false)
#else
    if (rect.x > rect.z) {
        hi = lo;  // nothing in this frame: no pixels
    } else
#endif
    {
        vec3 fd = impostorFrameDir(iv.frameCell), fr, fu;
        impostorBasis(fd, fr, fu);
        vec2 bl = vec2(1e30), bh = vec2(-1e30);
        bool ok = true;
        for (int k = 0; k < 8; ++k) {
            vec3 q = (fr * ((k & 1) != 0 ? rect.z : rect.x) + fu * ((k & 2) != 0 ? rect.w : rect.y) + fd * ((k & 4) != 0 ? 1.0 : -1.0)) *
                     uImpostorRadius;
            vec3 X = (model * vec4(q, 1.0)).xyz, w;
            if (perspective) {
                float den = dot(X - uRaySource.xyz, f);
                ok = ok && den < -1e-6 * dist;  // (a corner level with or behind the eye: the whole square)
                w = uRaySource.xyz + (X - uRaySource.xyz) * (dot(plane - uRaySource.xyz, f) / min(den, -1e-6 * dist));
            } else {
                w = X - f * dot(X - plane, f);
            }
            vec2 uv = vec2(dot(w - plane, right), dot(w - plane, up));
            bl = min(bl, uv);
            bh = max(bh, uv);
        }
        if (ok) {
            lo = max(lo, bl - 0.01 * extent);
            hi = min(hi, bh + 0.01 * extent);
        }
    }
    vec2 corner = vec2((gl_VertexID & 1) != 0 ? hi.x : lo.x, (gl_VertexID & 2) != 0 ? hi.y : lo.y);
    vec3 world = plane + right * corner.x + up * corner.y;
    iv.objPos = (inv * vec4(world, 1.0)).xyz;
    iv.instance = index;
    iv.fade = perspective ? impostorShareOf(entry, model) : 1.0;
    // The march's steps and the bisections grow with the rock's size on screen (a rock of a few
    // pixels traces in a few steps); half these counts gave the same pictures to 0.02/255 in the
    // impostor test.
    float pixels = uPixelsPerMetre > 0.0 ? R / dist * uPixelsPerMetre : 1e6;
    iv.steps = ivec2(clamp(int(pixels * 0.25), 3, 8), clamp(int(log2(max(pixels, 1.0))) + 1, 2, 6));
#if defined(DEPTH_ONLY)
    gl_Position = uDepthViewProj * vec4(world, 1.0);
#else
    gl_Position = frame.viewProj * vec4(world, 1.0);
#endif
}
