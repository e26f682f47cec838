// The depth pyramid (engine/render/GpuCull.cpp): level 0 holds the farthest depth of each 2 x 2
// pixels of the target (every sample of them), level l + 1 the farthest of 2 x 2 texels of level
// l. Sizes round down (GL's mip sizes), so the last texel of a row or column also takes the odd
// one left over: each texel covers all of the pixels below it, and a sphere whose nearest depth
// lies beyond a texel's value is hidden everywhere under that texel.
layout(local_size_x = 8, local_size_y = 8) in;

layout(r32f, binding = 1) writeonly uniform image2D uOut;
uniform ivec2 uInSize;   // the level read (pixels for the first)

#if defined(FROM_DEPTH_MS)
uniform sampler2DMS uDepth;
uniform int uSamples;
float at(ivec2 p) {
    float d = 0.0;
    for (int s = 0; s < uSamples; ++s) d = max(d, texelFetch(uDepth, p, s).r);
    return d;
}
#elif defined(FROM_DEPTH)
uniform sampler2D uDepth;
float at(ivec2 p) { return texelFetch(uDepth, p, 0).r; }
#else
layout(r32f, binding = 0) readonly uniform image2D uIn;
float at(ivec2 p) { return imageLoad(uIn, p).r; }
#endif

void main() {
    ivec2 o = ivec2(gl_GlobalInvocationID.xy);
    ivec2 outSize = imageSize(uOut);
    if (o.x >= outSize.x || o.y >= outSize.y) return;
    ivec2 p = 2 * o, last = uInSize - 1;
    ivec2 q = min(mix(p + 1, last, equal(o, outSize - 1)), last);  // the last texel reaches the last input
    float d = 0.0;
    for (int y = p.y; y <= q.y; ++y)
        for (int x = p.x; x <= q.x; ++x) d = max(d, at(ivec2(x, y)));
    imageStore(uOut, o, vec4(d));
}
