// Shared declarations: the per-frame uniform block and the per-instance data block.
// Keep in sync with FrameGpu / InstanceGpu in engine/render/Renderer.cpp.
#pragma once

layout(std140, binding = 0) uniform Frame {
    mat4 view;
    mat4 proj;
    mat4 viewProj;
    vec4 cameraPos;     // xyz
    vec4 sunDirection;  // xyz, towards the sun, normalised
    vec4 sunColor;      // rgb * intensity
    vec4 skyColor;      // rgb * intensity
    vec4 groundColor;   // rgb * intensity
    ivec4 options;      // x: debug view (0 shaded, 1 masks, 2 base normal, 3 geometric normal, 4 instance id), y: sun shadows on (programs built with SUN_SHADOWS)
    mat4 shadowViewProj;// world -> sun shadow map clip space
    vec4 shadowParams;  // x: texel size (uv), y: normal offset (m), z: depth bias, w: PCF radius (texels)
    mat4 shelterViewProj[4]; // world -> shelter map clip space, one per deposit direction in use
    vec4 shelterParams[4];   // x: texel size (uv), y: normal offset (m), z: depth bias (depth units), w: unused
} frame;

// One block per instance: its transform and its deposit parameters (DepositParams).
struct InstanceData {
    mat4 model;
    mat4 normalMatrix;      // inverse-transpose of the model's 3x3, in a mat4 for alignment
    vec4 coverage;          // x coverage, y transition, z thickness, w shadow width
    vec4 direction;         // xyz deposit direction (normalised), w profile (0 dot, 1 smoothstep)
    vec4 shadowColor;       // rgb, w rim power
    vec4 rimLight;          // rgb, w specular strength
    vec4 rimLightDeposit;   // rgb, w specular deposit strength
    vec4 gloss;             // x glossiness, y glossiness deposit, z normal deposit strength, w crevice
    vec4 depositXform;      // deposit texture transform: xy = DepositTiling * (cos, sin) of the rotation, zw = (cos, sin)
    vec4 depositOffset;     // xy offset (tiles), z detail tiling, w preset (texture array layer)
    vec4 depositColor;      // rgb multiplies DiffuseDeposit (8-texture form), w mapping (0 uv, 1 triplanar)
    vec4 packedColor;       // rgb colourises the grey deposit (merged form), w unused
    vec4 shelter;           // x shelter map (-1: none), y shelter strength
};

layout(std430, binding = 1) readonly buffer Instances {
    InstanceData instances[];
};

// The instances that survived culling this frame, grouped by LOD: each draw reads its range.
layout(std430, binding = 2) readonly buffer Visible {
    uint visible[];
};

float sat(float x) { return clamp(x, 0.0, 1.0); }

// The id view: instance index + 1 in base 256 over r, g, b (each digit / 255, exact in RGBA16F).
vec3 instanceColor(int index) {
    int k = index + 1;
    return vec3(float(k & 255), float((k >> 8) & 255), float((k >> 16) & 255)) / 255.0;
}
