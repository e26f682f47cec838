// What the vertex shaders (mesh.vert, terrain.vert) hand to the fragment shaders. The instance's
// parameters travel as flat varyings, read once per vertex from the Instances buffer: on llvmpipe
// a per-pixel SSBO read of ~20 floats cost more than a quarter of the deposit shader's time.
// Small rocks are the other way round (a few pixels, a few hundred vertices): PIXEL_PARAMS, the
// program of the coarsest LOD's draw, reads them per pixel instead (the 960x540 orbit of the
// default level, frames interleaved: 243 ms per vertex, 180 ms so). The values are the same bits
// either way, so the picture does not change (a GL test compares both).
// Linear functions of the UVs (detail and deposit texture coordinates) are computed per vertex.
// A vertex shader defines SCREE_VERTEX before including this file. Fragment shaders call
// loadInstanceParams() first and read the parameters from P.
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
#ifndef PIXEL_PARAMS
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
#endif
    flat int instance;  // index into Instances (the terrain's block for the terrain): the id view
} v;

#ifdef SCREE_VERTEX
void writeInstanceVaryings(int index, vec2 uv) {
    vec4 depositXform = instanceGroup(kDepositXform, index);
    vec4 depositOffset = instanceGroup(kDepositOffset, index);
#ifndef PIXEL_PARAMS
    v.coverage = instanceGroup(kCoverage, index);
    v.direction = instanceGroup(kDirection, index);
    v.shadowColor = instanceGroup(kShadowColor, index);
    v.rimLight = instanceGroup(kRimLight, index);
    v.rimLightDeposit = instanceGroup(kRimLightDeposit, index);
    v.gloss = instanceGroup(kGloss, index);
    v.depositXform = depositXform;
    v.depositOffset = depositOffset;
    v.depositColor = instanceGroup(kDepositColor, index);
    v.packedColor = instanceGroup(kPackedColor, index);
    v.shelter = instanceGroup(kShelter, index);
#endif
    v.instance = index;
    v.uv = uv;
    v.detailUv = uv * depositOffset.z;
    vec2 cs = depositXform.xy;
    v.depositUv = vec2(cs.x * uv.x - cs.y * uv.y, cs.y * uv.x + cs.x * uv.y) + depositOffset.xy;
}
#else
struct InstanceParams {
    vec4 coverage, direction, shadowColor, rimLight, rimLightDeposit, gloss, depositXform, depositOffset, depositColor, packedColor, shelter;
};
InstanceParams P;
void loadInstanceParams() {
#ifdef PIXEL_PARAMS
    int i = v.instance;
    P.coverage = instanceGroup(kCoverage, i);
    P.direction = instanceGroup(kDirection, i);
    P.shadowColor = instanceGroup(kShadowColor, i);
    P.rimLight = instanceGroup(kRimLight, i);
    P.rimLightDeposit = instanceGroup(kRimLightDeposit, i);
    P.gloss = instanceGroup(kGloss, i);
    P.depositXform = instanceGroup(kDepositXform, i);
    P.depositOffset = instanceGroup(kDepositOffset, i);
    P.depositColor = instanceGroup(kDepositColor, i);
    P.packedColor = instanceGroup(kPackedColor, i);
    P.shelter = instanceGroup(kShelter, i);
#else
    P = InstanceParams(v.coverage, v.direction, v.shadowColor, v.rimLight, v.rimLightDeposit, v.gloss, v.depositXform, v.depositOffset,
                       v.depositColor, v.packedColor, v.shelter);
#endif
}
#endif
