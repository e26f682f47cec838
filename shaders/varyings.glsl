// What the vertex shaders (mesh.vert, terrain.vert) hand to the fragment shaders. The instance's
// parameters travel as flat varyings, one vec4 per group of the instance layout, read once per
// vertex from the Instances buffer: on llvmpipe a per-pixel SSBO read of ~20 floats cost more
// than a quarter of the deposit shader's time. Small rocks are the other way round (a few pixels,
// a few hundred vertices): PIXEL_PARAMS, the program of the coarsest LOD's draw, reads them per
// pixel instead (the 960x540 orbit of the default level, frames interleaved: 243 ms per vertex,
// 180 ms so). The values are the same bits either way, so the picture does not change (a GL test
// compares both).
// Linear functions of the UVs (detail and deposit texture coordinates) are computed per vertex.
// A vertex shader defines SCREE_VERTEX before including this file. Fragment shaders call
// loadInstanceParams() first and read the parameters, by name, from P (InstanceParams, generated
// in instance_layout.glsl from engine/render/InstanceLayout.cpp).
#pragma once
#include "instance_layout.glsl"

#ifdef SCREE_VERTEX
#define SCREE_VARYING out
#else
#define SCREE_VARYING in
#endif

// The surface's fields, the same for a mesh's varyings and an impostor's traced pixel.
#define SCREE_SURFACE_FIELDS vec3 worldPos; vec3 normal; vec4 tangent; vec2 uv; vec2 detailUv; vec2 depositUv;

// (Included here, outside the #if: the include resolver's once-only list does not see #if.)
#include "fade.glsl"

#if defined(IMPOSTOR) && !defined(SCREE_VERTEX)
// An impostor's pixel: the fields found by tracing the pixel's ray (impostor.glsl), the
// parameters read per pixel.
#include "impostor.glsl"
struct ImpostorSurface {
    SCREE_SURFACE_FIELDS
    int instance;
} v;
#else
SCREE_VARYING VsOut {
    SCREE_SURFACE_FIELDS
#ifndef PIXEL_PARAMS
    SCREE_INSTANCE_VARYINGS
#endif
    flat int instance;  // index into Instances (the terrain's block for the terrain): the id view
    flat float fade;    // rocks: the impostor's share of the pixels in the cross-fade (fade.glsl); the terrain 0
} v;
#endif

#ifdef SCREE_VERTEX
void writeInstanceVaryings(int index, vec2 uv) {
    InstanceParams q = readInstanceParams(index);
#ifndef PIXEL_PARAMS
    SCREE_WRITE_INSTANCE_VARYINGS(index)
#endif
    v.instance = index;
    v.fade = 0.0;
    v.uv = uv;
    v.detailUv = uv * q.detailTiling;
    vec2 cs = q.depositXform.xy;
    v.depositUv = vec2(cs.x * uv.x - cs.y * uv.y, cs.y * uv.x + cs.x * uv.y) + q.textureOffset;
}
#else
InstanceParams P;
#ifdef IMPOSTOR
// Traces the pixel (discarding it where the ray misses the rock), writes its depth and fills v.
void impostorSurface() {
    ImpostorSample hit;
    if (!impostorTrace(hit)) discard;
    int index = iv.instance;
    mat4 model = instanceModel(index);
    gl_FragDepth = impostorDepth(frame.viewProj, model, hit.position);
    ImpostorTexel t = impostorFetch(hit);
    v.worldPos = (model * vec4(hit.position, 1.0)).xyz;
    v.normal = instanceNormalMatrix(index) * t.normal;
    v.tangent = vec4(mat3(model) * t.tangent.xyz, t.tangent.w);
    v.uv = t.uv;
    v.instance = index;
}
#endif
void loadInstanceParams() {
#if !defined(IMPOSTOR) && !defined(TERRAIN)
    // (Not in the terrain's program: a discard there costs llvmpipe its early depth test, and
    // the terrain is most of the frame.)
    if (meshFadesOut(v.fade)) discard;
#endif
#ifdef IMPOSTOR
    impostorSurface();
    P = readInstanceParams(v.instance);
    v.detailUv = v.uv * P.detailTiling;
    vec2 cs = P.depositXform.xy;
    v.depositUv = vec2(cs.x * v.uv.x - cs.y * v.uv.y, cs.y * v.uv.x + cs.x * v.uv.y) + P.textureOffset;
#elif defined(PIXEL_PARAMS)
    P = readInstanceParams(v.instance);
#else
    P = SCREE_VARYING_INSTANCE_PARAMS;
#endif
}
#endif
