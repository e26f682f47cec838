#include "core/Noise.h"

#include <cmath>

namespace scree {
namespace {

inline uint32_t hash3(int32_t x, int32_t y, int32_t z, uint32_t seed) {
    // A small integer hash (a variant of the "lowbias32" finaliser over a linear combination).
    uint32_t h = seed * 0x9E3779B9u;
    h ^= static_cast<uint32_t>(x) * 0x85EBCA6Bu;
    h ^= static_cast<uint32_t>(y) * 0xC2B2AE35u;
    h ^= static_cast<uint32_t>(z) * 0x27D4EB2Fu;
    h ^= h >> 16;
    h *= 0x7FEB352Du;
    h ^= h >> 15;
    h *= 0x846CA68Bu;
    h ^= h >> 16;
    return h;
}

inline float fade(float t) { return t * t * t * (t * (t * 6.f - 15.f) + 10.f); }
inline float lerp(float a, float b, float t) { return a + (b - a) * t; }

inline float grad2(uint32_t h, float x, float y) {
    // 8 directions on the unit circle-ish (the classic Perlin set for 2D).
    switch (h & 7u) {
        case 0: return x + y;
        case 1: return -x + y;
        case 2: return x - y;
        case 3: return -x - y;
        case 4: return x;
        case 5: return -x;
        case 6: return y;
        default: return -y;
    }
}

inline float grad3(uint32_t h, float x, float y, float z) {
    switch (h % 12u) {  // the 12 cube-edge directions
        case 0: return x + y;
        case 1: return -x + y;
        case 2: return x - y;
        case 3: return -x - y;
        case 4: return x + z;
        case 5: return -x + z;
        case 6: return x - z;
        case 7: return -x - z;
        case 8: return y + z;
        case 9: return -y + z;
        case 10: return y - z;
        default: return -y - z;
    }
}

inline int32_t wrap(int32_t i, int period) {
    if (period <= 0) return i;
    int32_t m = i % period;
    return m < 0 ? m + period : m;
}

}  // namespace

float gradientNoise2(glm::vec2 p, uint32_t seed, int period) {
    float fx = std::floor(p.x), fy = std::floor(p.y);
    int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy);
    float x = p.x - fx, y = p.y - fy;
    int32_t x0 = wrap(ix, period), x1 = wrap(ix + 1, period);
    int32_t y0 = wrap(iy, period), y1 = wrap(iy + 1, period);
    float n00 = grad2(hash3(x0, y0, 0, seed), x, y);
    float n10 = grad2(hash3(x1, y0, 0, seed), x - 1.f, y);
    float n01 = grad2(hash3(x0, y1, 0, seed), x, y - 1.f);
    float n11 = grad2(hash3(x1, y1, 0, seed), x - 1.f, y - 1.f);
    float u = fade(x), v = fade(y);
    return lerp(lerp(n00, n10, u), lerp(n01, n11, u), v);
}

float gradientNoise3(glm::vec3 p, uint32_t seed) {
    float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
    int32_t ix = static_cast<int32_t>(fx), iy = static_cast<int32_t>(fy), iz = static_cast<int32_t>(fz);
    float x = p.x - fx, y = p.y - fy, z = p.z - fz;
    float u = fade(x), v = fade(y), w = fade(z);
    auto g = [&](int dx, int dy, int dz) {
        return grad3(hash3(ix + dx, iy + dy, iz + dz, seed), x - dx, y - dy, z - dz);
    };
    float x00 = lerp(g(0, 0, 0), g(1, 0, 0), u);
    float x10 = lerp(g(0, 1, 0), g(1, 1, 0), u);
    float x01 = lerp(g(0, 0, 1), g(1, 0, 1), u);
    float x11 = lerp(g(0, 1, 1), g(1, 1, 1), u);
    return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

namespace {
struct Resolved {
    int octaves;
    float lacunarity, gain;
};
Resolved resolve(const FractalDesc& d) {
    return {d.octaves > 0 ? d.octaves : 5, d.lacunarity > 0.f ? d.lacunarity : 2.f,
            d.gain > 0.f ? d.gain : 0.5f};
}
}  // namespace

float fbm2(glm::vec2 p, const FractalDesc& d, int period) {
    Resolved r = resolve(d);
    float sum = 0.f, amp = 1.f, norm = 0.f, freq = 1.f;
    for (int i = 0; i < r.octaves; ++i) {
        int per = period > 0 ? static_cast<int>(std::lround(period * freq)) : 0;
        sum += amp * gradientNoise2(p * freq, d.seed + 1013u * static_cast<uint32_t>(i), per);
        norm += amp;
        amp *= r.gain;
        freq *= r.lacunarity;
    }
    return sum / norm;
}

float fbm3(glm::vec3 p, const FractalDesc& d) {
    Resolved r = resolve(d);
    float sum = 0.f, amp = 1.f, norm = 0.f, freq = 1.f;
    for (int i = 0; i < r.octaves; ++i) {
        sum += amp * gradientNoise3(p * freq, d.seed + 1013u * static_cast<uint32_t>(i));
        norm += amp;
        amp *= r.gain;
        freq *= r.lacunarity;
    }
    return sum / norm;
}

float ridged2(glm::vec2 p, const FractalDesc& d, int period) {
    Resolved r = resolve(d);
    float sum = 0.f, amp = 1.f, norm = 0.f, freq = 1.f, weight = 1.f;
    for (int i = 0; i < r.octaves; ++i) {
        int per = period > 0 ? static_cast<int>(std::lround(period * freq)) : 0;
        float n = 1.f - std::fabs(gradientNoise2(p * freq, d.seed + 7919u * static_cast<uint32_t>(i), per));
        n *= n;
        n *= weight;
        weight = std::fmin(1.f, std::fmax(0.f, n * 2.f));
        sum += amp * n;
        norm += amp;
        amp *= r.gain;
        freq *= r.lacunarity;
    }
    return sum / norm;
}

float ridged3(glm::vec3 p, const FractalDesc& d) {
    Resolved r = resolve(d);
    float sum = 0.f, amp = 1.f, norm = 0.f, freq = 1.f, weight = 1.f;
    for (int i = 0; i < r.octaves; ++i) {
        float n = 1.f - std::fabs(gradientNoise3(p * freq, d.seed + 7919u * static_cast<uint32_t>(i)));
        n *= n;
        n *= weight;
        weight = std::fmin(1.f, std::fmax(0.f, n * 2.f));
        sum += amp * n;
        norm += amp;
        amp *= r.gain;
        freq *= r.lacunarity;
    }
    return sum / norm;
}

}  // namespace scree
