// What the vertex shaders (mesh.vert, terrain.vert) hand to the fragment shaders. The instance's
// parameters travel as flat varyings, read once per vertex from the Instances buffer: on llvmpipe
// a per-pixel SSBO read of ~20 floats cost more than a quarter of the deposit shader's time.
// Linear functions of the UVs (detail and deposit texture coordinates) are computed per vertex.
// A vertex shader defines SCREE_VERTEX before including this file.
#pragma once

#ifdef SCREE_VERTEX
#define SCREE_VARYING out
#else
#define SCREE_VARYING in
#endif

SCREE_VARYING VsOut {
    vec3 worldPos;
    vec3 normal;
    vec4 tangent;
    vec2 uv;
    vec2 detailUv;
    vec2 depositUv;
    flat vec4 coverage;
    flat vec4 direction;
    flat vec4 shadowColor;
    flat vec4 rimLight;
    flat vec4 rimLightDeposit;
    flat vec4 gloss;
    flat vec4 depositXform;
    flat vec4 depositOffset;
    flat vec4 depositColor;
    flat vec4 packedColor;
    flat vec4 shelter;
    flat int instance;  // index into Instances (the terrain's block for the terrain): the id view
} v;

#ifdef SCREE_VERTEX
void writeInstanceVaryings(int index, vec2 uv) {
    InstanceData I = instances[index];
    v.coverage = I.coverage;
    v.direction = I.direction;
    v.shadowColor = I.shadowColor;
    v.rimLight = I.rimLight;
    v.rimLightDeposit = I.rimLightDeposit;
    v.gloss = I.gloss;
    v.depositXform = I.depositXform;
    v.depositOffset = I.depositOffset;
    v.depositColor = I.depositColor;
    v.packedColor = I.packedColor;
    v.shelter = I.shelter;
    v.instance = index;
    v.uv = uv;
    v.detailUv = uv * I.depositOffset.z;
    vec2 cs = I.depositXform.xy;
    v.depositUv = vec2(cs.x * uv.x - cs.y * uv.y, cs.y * uv.x + cs.x * uv.y) + I.depositOffset.xy;
}
#endif
