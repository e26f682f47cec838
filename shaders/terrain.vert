// Terrain vertex shader: chunked LOD over a height texture. Every chunk is the same grid patch
// (64 quads a side at LOD 0, half as many per LOD step) drawn instanced, one draw per LOD; a
// chunk's first post and post stride come from the Chunks buffer. Heights are fetched exactly at
// the posts; the normal and tangent come from the neighbouring posts at full resolution, as
// Heightfield::buildMesh computes them. Patch-edge "skirt" vertices hang below the edge (as deep
// as the chunk's and its neighbours' errors: the renderer's Chunks.w) so that a coarser neighbour
// never opens a crack. DEPTH_ONLY: the sun shadow and shelter passes.
#define SCREE_VERTEX
#include "common.glsl"
#include "varyings.glsl"

layout(location = 0) in vec3 aGrid;  // xy: post offset within the patch (in LOD steps), z: 1 on the skirt

layout(std430, binding = 3) readonly buffer Chunks {
    ivec4 chunks[];  // xy: first post, z: post stride (1 << lod), w: skirt depth in metres (float bits)
};
layout(binding = 10) uniform sampler2D uHeights;  // R32F, one texel per post

uniform int uChunkBase;
uniform int uTerrainInstance;  // index of the terrain's block in Instances
uniform int uResolution;       // posts per side
uniform vec4 uTerrain;         // x: world x (= z) of post 0, y: post spacing, z: unused, w: texture tiling

uniform mat4 uDepthViewProj;  // DEPTH_ONLY

float heightAt(ivec2 p) {
    return texelFetch(uHeights, clamp(p, ivec2(0), ivec2(uResolution - 1)), 0).r;
}

void main() {
    ivec4 c = chunks[uChunkBase + gl_InstanceID];
    ivec2 post = min(c.xy + ivec2(aGrid.xy) * c.z, ivec2(uResolution - 1));
    float s = uTerrain.y;
    float h = heightAt(post);
    float hl = heightAt(post - ivec2(1, 0)), hr = heightAt(post + ivec2(1, 0));
    float hd = heightAt(post - ivec2(0, 1)), hu = heightAt(post + ivec2(0, 1));
    vec3 n = normalize(vec3(-(hr - hl), 2.0 * s, -(hu - hd)));
    vec3 t = vec3(1.0, (hr - hl) / (2.0 * s), 0.0);
    t = normalize(t - n * dot(n, t));
    vec3 world = vec3(uTerrain.x + float(post.x) * s, h - aGrid.z * intBitsToFloat(c.w), uTerrain.x + float(post.y) * s);
#if defined(DEPTH_ONLY)
    gl_Position = uDepthViewProj * vec4(world, 1.0);
#elif defined(PICK)
    v.instance = uTerrainInstance;
    v.fade = 0.0;
    gl_Position = frame.viewProj * vec4(world, 1.0);
#else
    v.worldPos = world;
    v.normal = n;
    v.tangent = vec4(t, -1.0);  // uv = xz * tiling: see Heightfield::buildMesh for the sign
    writeInstanceVaryings(uTerrainInstance, world.xz * uTerrain.w);
    gl_Position = frame.viewProj * vec4(world, 1.0);
#endif
}
