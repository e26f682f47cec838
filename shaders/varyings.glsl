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
    v.coverage = instanceGroup(kCoverage, index);
    v.direction = instanceGroup(kDirection, index);
    v.shadowColor = instanceGroup(kShadowColor, index);
    v.rimLight = instanceGroup(kRimLight, index);
    v.rimLightDeposit = instanceGroup(kRimLightDeposit, index);
    v.gloss = instanceGroup(kGloss, index);
    v.depositXform = instanceGroup(kDepositXform, index);
    v.depositOffset = instanceGroup(kDepositOffset, index);
    v.depositColor = instanceGroup(kDepositColor, index);
    v.packedColor = instanceGroup(kPackedColor, index);
    v.shelter = instanceGroup(kShelter, index);
    v.instance = index;
    v.uv = uv;
    v.detailUv = uv * v.depositOffset.z;
    vec2 cs = v.depositXform.xy;
    v.depositUv = vec2(cs.x * uv.x - cs.y * uv.y, cs.y * uv.x + cs.x * uv.y) + v.depositOffset.xy;
}
#endif
