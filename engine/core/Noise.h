// Deterministic gradient noise (Perlin-style, integer-hashed lattice: no tables, same values on
// every platform) and the fractal sums built on it. Periodic variants tile exactly, for textures.
//
//   float h = fbm2({x * 0.05f, z * 0.05f}, {.octaves = 5, .seed = 7});
//   float r = ridged3(p * 4.0f, {.octaves = 4, .seed = 3});
#pragma once
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace scree {

struct FractalDesc {
    int octaves = 0;         // 0 -> 5
    float lacunarity = 0.f;  // 0 -> 2
    float gain = 0.f;        // 0 -> 0.5
    uint32_t seed = 0;
};

// Gradient noise in about [-1, 1]. `period` > 0 makes the 2D noise tile every `period` units.
float gradientNoise2(glm::vec2 p, uint32_t seed, int period = 0);
float gradientNoise3(glm::vec3 p, uint32_t seed);

// Fractal Brownian motion normalised to about [-1, 1]. With a period, octave k tiles every
// period * lacunarity^k, so use an integer lacunarity (2) for exactly tiling textures.
float fbm2(glm::vec2 p, const FractalDesc& d, int period = 0);
float fbm3(glm::vec3 p, const FractalDesc& d);
// Ridged multifractal (Musgrave), in about [0, 1]: sharp crests, for rock and mountains.
float ridged2(glm::vec2 p, const FractalDesc& d, int period = 0);
float ridged3(glm::vec3 p, const FractalDesc& d);

}  // namespace scree
