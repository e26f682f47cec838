// Terrain: heightfield sampling, hydraulic and thermal erosion (shape, determinism, bounds, mass),
// heightmap export and import (round trips, row order, bad input refused with the file named).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numeric>

#include "asset/Image.h"
#include "terrain/Erosion.h"
#include "terrain/Heightfield.h"
#include "terrain/HeightmapIO.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {

std::string tempDir(const std::string& name) {
    fs::path d = fs::path(::testing::TempDir()) / ("scree_terrain_" + name + "_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d.string();
}

// A plane h = a x + b z + c sampled on the posts of a `size`-metre field.
Heightfield plane(int res, float size, float a, float b, float c) {
    std::vector<float> h(size_t(res) * size_t(res));
    const float step = size / float(res - 1);
    for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
            float x = -0.5f * size + float(i) * step, z = -0.5f * size + float(j) * step;
            h[size_t(j) * size_t(res) + size_t(i)] = a * x + b * z + c;
        }
    return Heightfield::fromPosts(res, size, std::move(h));
}

// The test terrain: 129 posts over 64 m, 0.5 m apart, the default noise (about 1.8 m of relief).
constexpr int kRes = 129;
Heightfield testTerrain(uint32_t seed = 1) { return Heightfield::generate({.resolution = kRes, .seed = seed}); }
float testSpacing() { return 64.f / float(kRes - 1); }

double rmsDifference(const std::vector<float>& a, const std::vector<float>& b) {
    double s = 0;
    for (size_t k = 0; k < a.size(); ++k) s += (double(a[k]) - b[k]) * (double(a[k]) - b[k]);
    return std::sqrt(s / double(a.size()));
}

// Mean |discrete Laplacian|: small-scale roughness, which gullies raise.
double roughness(const std::vector<float>& h, int res) {
    double s = 0;
    for (int j = 1; j < res - 1; ++j)
        for (int i = 1; i < res - 1; ++i) {
            size_t c = size_t(j) * size_t(res) + size_t(i);
            s += std::fabs(4.0 * h[c] - h[c - 1] - h[c + 1] - h[c - size_t(res)] - h[c + size_t(res)]);
        }
    return s / double((res - 2) * (res - 2));
}

// Steepest angle between 8-neighbours, in degrees.
double maxSlopeDegrees(const std::vector<float>& h, int res, float spacing) {
    double best = 0;
    for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i)
            for (auto [di, dj] : {std::pair{1, 0}, {0, 1}, {1, 1}, {1, -1}}) {
                int pi = i + di, pj = j + dj;
                if (pi >= res || pj < 0 || pj >= res) continue;
                double dh = std::fabs(double(h[size_t(j) * res + i]) - h[size_t(pj) * res + pi]);
                double dist = spacing * std::sqrt(double(di * di + dj * dj));
                best = std::max(best, std::atan(dh / dist) * 57.29577951);
            }
    return best;
}

double sum(const std::vector<float>& h) { return std::accumulate(h.begin(), h.end(), 0.0); }

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

// ---- Sampling -------------------------------------------------------------------------------

TEST(TerrainTest, HeightAtPostsEqualsPostsAndIsBilinearBetween) {
    std::vector<float> h = {0.f, 1.f, 2.f,  //
                            3.f, 5.f, 4.f,  //
                            7.f, 6.f, 9.f};
    Heightfield f = Heightfield::fromPosts(3, 10.f, h);
    ASSERT_EQ(f.resolution(), 3);
    EXPECT_FLOAT_EQ(f.size(), 10.f);
    EXPECT_FLOAT_EQ(f.spacing(), 5.f);
    EXPECT_EQ(f.posts(), h);
    EXPECT_FLOAT_EQ(f.minHeight(), 0.f);
    EXPECT_FLOAT_EQ(f.maxHeight(), 9.f);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            EXPECT_FLOAT_EQ(f.post(i, j), h[size_t(j) * 3 + size_t(i)]);
            EXPECT_FLOAT_EQ(f.height(-5.f + 5.f * float(i), -5.f + 5.f * float(j)), f.post(i, j)) << i << "," << j;
        }
    EXPECT_FLOAT_EQ(f.height(-2.5f, -5.f), 0.5f);                          // midway along X
    EXPECT_FLOAT_EQ(f.height(-5.f, -2.5f), 1.5f);                          // midway along Z
    EXPECT_FLOAT_EQ(f.height(-2.5f, -2.5f), (0.f + 1.f + 3.f + 5.f) / 4);  // cell centre
    EXPECT_FLOAT_EQ(f.height(-100.f, -100.f), 0.f);                        // clamped to the edge
}

TEST(TerrainTest, NormalOfTiltedPlaneIsExactAndSlopeOf45DegreesIs45) {
    Heightfield f = plane(33, 32.f, 0.5f, -0.25f, 2.f);
    glm::vec3 expected = glm::normalize(glm::vec3(-0.5f, 1.f, 0.25f));
    for (glm::vec2 p : {glm::vec2(0.f, 0.f), glm::vec2(3.3f, -7.1f), glm::vec2(-10.2f, 12.5f)}) {
        glm::vec3 n = f.normal(p.x, p.y);
        EXPECT_NEAR(n.x, expected.x, 1e-5f);
        EXPECT_NEAR(n.y, expected.y, 1e-5f);
        EXPECT_NEAR(n.z, expected.z, 1e-5f);
        EXPECT_NEAR(f.height(p.x, p.y), 0.5f * p.x - 0.25f * p.y + 2.f, 1e-4f);
    }
    Heightfield ramp = plane(17, 16.f, 0.f, 1.f, 0.f);  // rises 1 m per metre along +Z
    EXPECT_NEAR(ramp.slopeDegrees(1.3f, -2.7f), 45.f, 1e-3f);
    EXPECT_NEAR(plane(17, 16.f, 0.f, 0.f, 3.f).slopeDegrees(0.f, 0.f), 0.f, 1e-3f);
}

TEST(TerrainTest, FromPostsMisuseGivesAFlatField) {
    Heightfield f = Heightfield::fromPosts(4, 10.f, std::vector<float>(7, 1.f));  // 7 != 16
    EXPECT_EQ(f.resolution(), 2);
    EXPECT_EQ(f.posts().size(), 4u);
    EXPECT_EQ(f.maxHeight(), 0.f);
    Heightfield g = Heightfield::fromPosts(2, 5.f, {0.f, NAN, 1.f, 2.f});
    EXPECT_EQ(g.minHeight(), 0.f);
    EXPECT_EQ(g.maxHeight(), 0.f);
}

// ---- Hydraulic erosion ----------------------------------------------------------------------

TEST(TerrainTest, HydraulicErosionCarvesHighGroundAndDepositsBelow) {
    Heightfield base = testTerrain();
    std::vector<float> h = base.posts();
    erodeHydraulic(h, kRes, testSpacing(), {.droplets = 20000});
    const float range = base.maxHeight() - base.minHeight();

    EXPECT_GT(rmsDifference(h, base.posts()), 0.03 * range);
    // Gullies: small-scale roughness rises clearly above that of the smooth noise.
    EXPECT_GT(roughness(h, kRes), 1.4 * roughness(base.posts(), kRes));
    // Material moves downhill: lowered posts sit well above raised ones (fans, filled hollows).
    double lowered = 0, raised = 0;
    int nLowered = 0, nRaised = 0;
    for (size_t k = 0; k < h.size(); ++k) {
        float d = h[k] - base.posts()[k];
        if (d < -0.01f * range) lowered += base.posts()[k], ++nLowered;
        if (d > 0.01f * range) raised += base.posts()[k], ++nRaised;
    }
    ASSERT_GT(nLowered, int(h.size() / 10));
    ASSERT_GT(nRaised, int(h.size() / 20));
    EXPECT_GT(lowered / nLowered - raised / nRaised, 0.15 * range);
}

TEST(TerrainTest, HydraulicErosionStaysFiniteAndWithinTheOriginalRange) {
    Heightfield base = testTerrain(5);
    std::vector<float> h = base.posts();
    // Strong settings, a big brush and many long-lived droplets: the edge cases get exercised.
    erodeHydraulic(h, kRes, testSpacing(),
                   {.droplets = 10000, .maxSteps = 200, .capacity = 20.f, .erodeRate = 0.9f, .radius = 5});
    const float eps = 1e-5f * (base.maxHeight() - base.minHeight());
    for (float v : h) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, base.minHeight() - eps);
        ASSERT_LE(v, base.maxHeight() + eps);
    }
}

TEST(TerrainTest, HydraulicErosionIsDeterministicAndSeeded) {
    Heightfield base = testTerrain();
    std::vector<float> a = base.posts(), b = base.posts(), c = base.posts();
    erodeHydraulic(a, kRes, testSpacing(), {.droplets = 5000, .seed = 7});
    erodeHydraulic(b, kRes, testSpacing(), {.droplets = 5000, .seed = 7});
    erodeHydraulic(c, kRes, testSpacing(), {.droplets = 5000, .seed = 8});
    EXPECT_EQ(a, b);  // bit-identical
    EXPECT_NE(a, c);
    EXPECT_GT(rmsDifference(a, c), 1e-3);
}

TEST(TerrainTest, ErosionIsScaleAware) {
    // Twice the spacing and twice the heights: exactly twice the result (powers of two scale
    // every float operation exactly), so the parameters mean the same at every scale.
    Heightfield base = testTerrain();
    std::vector<float> a = base.posts(), b = base.posts();
    for (float& v : b) v *= 2.f;
    ErosionDesc e{.droplets = 3000, .thermalIterations = 5, .talusDegrees = 20.f};
    erodeHydraulic(a, kRes, testSpacing(), e);
    erodeThermal(a, kRes, testSpacing(), e);
    erodeHydraulic(b, kRes, 2.f * testSpacing(), e);
    erodeThermal(b, kRes, 2.f * testSpacing(), e);
    for (size_t k = 0; k < a.size(); ++k) ASSERT_EQ(2.f * a[k], b[k]) << k;
}

// ---- Thermal erosion ------------------------------------------------------------------------

TEST(TerrainTest, ThermalErosionConservesMassAndFlattensSlopesToTalus) {
    // A steep ridged terrain: 12 m of relief over 16 m, slopes far above 35 degrees.
    const int res = 65;
    const float spacing = 0.25f;
    auto steep = [&] {
        std::vector<float> h =
            Heightfield::generate({.size = 16.f, .resolution = res, .height = 24.f, .frequency = 0.15f}).posts();
        for (float& v : h) v += 20.f;  // all positive, so the relative mass check means something
        return h;
    };
    std::vector<float> h = steep();
    const double before = sum(h), slopeBefore = maxSlopeDegrees(h, res, spacing);
    ASSERT_GT(slopeBefore, 60.0);

    const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
    const float minBefore = *lo, maxBefore = *hi;

    // Slumping is diffusive: a slope relaxes over many iterations (about 400 at the default rate
    // 0.5 here, 200 at rate 1).
    ErosionDesc e{.thermalIterations = 200, .talusDegrees = 35.f, .thermalRate = 1.f};
    erodeThermal(h, res, spacing, e);
    EXPECT_NEAR(sum(h), before, 1e-3 * before);
    double slopeAfter = maxSlopeDegrees(h, res, spacing);
    EXPECT_LT(slopeAfter, 37.0) << "before " << slopeBefore;
    EXPECT_GT(slopeAfter, 34.0);  // settles at the talus angle, not flatter
    for (float v : h) {
        ASSERT_GE(v, minBefore);  // no overshoot: pits do not become spikes
        ASSERT_LE(v, maxBefore);
    }

    std::vector<float> again = steep();
    erodeThermal(again, res, spacing, e);
    EXPECT_EQ(again, h);  // deterministic
}

TEST(TerrainTest, ThermalErosionFillsAPitWithoutRaisingASpike) {
    // One post 10 m deep in flat ground: all eight neighbours pour into it at once. Their sum
    // must not lift it above them (uncapped Jacobi slumping would raise it 10 m above).
    std::vector<float> h(9 * 9, 10.f);
    h[4 * 9 + 4] = 0.f;
    for (int it = 1; it <= 20; ++it) {
        erodeThermal(h, 9, 1.f, {.thermalIterations = 1, .thermalRate = 1.f});
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
                ASSERT_LE(h[4 * 9 + 4], h[(4 + dj) * 9 + 4 + di] + 1e-4f) << "iteration " << it;
    }
    EXPECT_NEAR(sum(h), 80 * 10.0, 1e-3);
    EXPECT_GT(h[4 * 9 + 4], 5.f);  // and it does fill
}

TEST(TerrainTest, ThermalErosionLeavesGentleSlopesAlone) {
    Heightfield ramp = plane(33, 32.f, 0.3f, 0.2f, 1.f);  // about 20 degrees
    std::vector<float> h = ramp.posts();
    erodeThermal(h, 33, ramp.spacing(), {.thermalIterations = 10, .talusDegrees = 35.f});
    EXPECT_EQ(h, ramp.posts());
}

TEST(TerrainTest, GenerateAppliesErosionAndMixesTheTerrainSeed) {
    TerrainDesc d{.resolution = 65, .seed = 3};
    Heightfield plain = Heightfield::generate(d);
    d.erosion = {.droplets = 3000, .thermalIterations = 3, .talusDegrees = 10.f};
    Heightfield eroded = Heightfield::generate(d);
    EXPECT_NE(plain.posts(), eroded.posts());
    EXPECT_EQ(Heightfield::generate(d).posts(), eroded.posts());
    // generate() = noise, then hydraulic and thermal erosion with the mixed seed (which is what
    // eroding an imported heightmap the same way needs).
    Heightfield noise = Heightfield::generate({.resolution = 65, .seed = 3});
    std::vector<float> manual = noise.posts();
    ErosionDesc m = d.erosion;
    m.seed = mixedErosionSeed(3, d.erosion.seed);
    erodeHydraulic(manual, 65, noise.spacing(), m);
    erodeThermal(manual, 65, noise.spacing(), m);
    EXPECT_EQ(manual, eroded.posts());
    EXPECT_NE(mixedErosionSeed(3, 1), mixedErosionSeed(4, 1));  // a new terrain seed rains elsewhere
    EXPECT_NE(mixedErosionSeed(3, 1), mixedErosionSeed(3, 2));
    EXPECT_LE(eroded.maxHeight(), plain.maxHeight());
    EXPECT_GE(eroded.minHeight(), plain.minHeight());
}

// ---- Heightmap import and export ------------------------------------------------------------

TEST(TerrainTest, HeightmapRoundTripsThroughPngTiffAndExr) {
    const std::string dir = tempDir("roundtrip");
    Heightfield field = Heightfield::generate({.size = 48.f, .resolution = 97, .height = 30.f, .seed = 9});
    const float range = field.maxHeight() - field.minHeight();
    for (const char* ext : {".png", ".tif", ".exr"}) {
        const std::string path = dir + "/height" + ext;
        HeightmapImport used;
        Status s = saveHeightmap(path, field, {}, &used);
        ASSERT_TRUE(s) << s.error();
        EXPECT_FLOAT_EQ(used.metresPerPixel, 0.5f);
        EXPECT_EQ(used.minHeight, field.minHeight());
        EXPECT_EQ(used.maxHeight, field.maxHeight());
        Result<Heightfield> back = loadHeightmap(path, used);
        ASSERT_TRUE(back) << back.error();
        EXPECT_EQ(back->resolution(), field.resolution()) << ext;
        EXPECT_FLOAT_EQ(back->size(), field.size()) << ext;
        const bool exr = std::string(ext) == ".exr";
        const float tol = exr ? 1e-6f * range : range / 65535.f;
        float worst = 0.f;
        for (size_t k = 0; k < field.posts().size(); ++k)
            worst = std::max(worst, std::fabs(back->posts()[k] - field.posts()[k]));
        EXPECT_LE(worst, tol) << ext;
        if (!exr) {
            EXPECT_GT(worst, 0.f) << ext;  // really went through 16 bits
        }
    }
}

TEST(TerrainTest, HeightmapRowZeroIsPostRowZeroAndExplicitRangesClamp) {
    const std::string dir = tempDir("rows");
    Heightfield ramp = plane(9, 8.f, 0.f, 1.f, 0.f);  // -4 m at j = 0 (z = -4) up to +4 m at j = 8
    const std::string path = dir + "/ramp.png";
    ASSERT_TRUE(saveHeightmap(path, ramp, {.minHeight = -2.f, .maxHeight = 2.f}));
    Result<Image> img = loadImage(path);
    ASSERT_TRUE(img) << img.error();
    ASSERT_EQ(img->channels, 1);
    EXPECT_EQ(img->at(3, 0)[0], 0.f);  // row 0: z = -4, clamped to the range's bottom
    EXPECT_EQ(img->at(3, 8)[0], 1.f);
    EXPECT_NEAR(img->at(5, 4)[0], 0.5f, 1.f / 65535.f);  // z = 0 maps to mid-range
    EXPECT_NEAR(img->at(0, 3)[0], 0.25f, 1.f / 65535.f);

    // A flat field still exports (as 0, with a 1 m range) and comes back flat at its height.
    HeightmapImport used;
    ASSERT_TRUE(saveHeightmap(dir + "/flat.exr", plane(5, 4.f, 0.f, 0.f, 7.f), {}, &used));
    Result<Heightfield> flat = loadHeightmap(dir + "/flat.exr", used);
    ASSERT_TRUE(flat) << flat.error();
    EXPECT_EQ(flat->minHeight(), 7.f);
    EXPECT_EQ(flat->maxHeight(), 7.f);
}

TEST(TerrainTest, HeightmapTakesChannelZeroOfColourImages) {
    const std::string dir = tempDir("rgb");
    Image img(3, 3, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) img.at(x, y)[0] = float(y * 3 + x) / 8.f, img.at(x, y)[1] = 1.f;
    ASSERT_TRUE(saveImage(dir + "/rgb.png", img, {.bits = 16}));
    Result<Heightfield> h =
        loadHeightmap(dir + "/rgb.png", {.metresPerPixel = 2.f, .minHeight = 10.f, .maxHeight = 18.f});
    ASSERT_TRUE(h) << h.error();
    EXPECT_FLOAT_EQ(h->size(), 4.f);
    EXPECT_NEAR(h->post(2, 1), 15.f, 1e-3f);
}

TEST(TerrainTest, BadHeightmapsAndRangesAreRefusedNamingTheFile) {
    const std::string dir = tempDir("bad");
    const std::string good = dir + "/good.png", wide = dir + "/wide.png", tiny = dir + "/tiny.png";
    ASSERT_TRUE(saveHeightmap(good, plane(5, 4.f, 1.f, 0.f, 0.f)));
    ASSERT_TRUE(saveImage(wide, Image(5, 4, 1), {.bits = 16}));
    ASSERT_TRUE(saveImage(tiny, Image(1, 1, 1), {.bits = 16}));

    auto refused = [](const std::string& path, const HeightmapImport& imp, const std::string& what) {
        Result<Heightfield> r = loadHeightmap(path, imp);
        ASSERT_FALSE(r) << path;
        EXPECT_TRUE(startsWith(r.error(), path + ": ")) << r.error();
        EXPECT_NE(r.error().find(what), std::string::npos) << r.error();
        EXPECT_EQ(r.error().find('\n'), std::string::npos);
    };
    refused(dir + "/missing.png", {}, "not found");
    refused(wide, {}, "5x4");
    refused(wide, {}, "square");
    refused(tiny, {}, "2x2");
    refused(good, {.minHeight = 5.f, .maxHeight = 5.f}, "max height");
    refused(good, {.minHeight = 5.f, .maxHeight = 1.f}, "max height");
    refused(good, {.maxHeight = INFINITY}, "not finite");
    refused(good, {.metresPerPixel = 0.f}, "metres per pixel");
    refused(good, {.metresPerPixel = NAN}, "metres per pixel");
    EXPECT_TRUE(loadHeightmap(good, {}));

    Image nan(3, 3, 1);
    nan.at(1, 1)[0] = NAN;
    ASSERT_TRUE(saveImage(dir + "/nan.exr", nan, {.bits = 32}));
    refused(dir + "/nan.exr", {}, "NaN");

    Heightfield f = plane(5, 4.f, 1.f, 0.f, 0.f);
    Status s = saveHeightmap(dir + "/h.jpg", f);
    ASSERT_FALSE(s);
    EXPECT_TRUE(startsWith(s.error(), dir + "/h.jpg: ")) << s.error();
    s = saveHeightmap(dir + "/h.png", f, {.bits = 12});
    ASSERT_FALSE(s);
    EXPECT_TRUE(startsWith(s.error(), dir + "/h.png: ")) << s.error();
    s = saveHeightmap(dir + "/h.png", f, {.minHeight = 3.f, .maxHeight = 3.f});
    ASSERT_FALSE(s);
    EXPECT_FALSE(fs::exists(dir + "/h.png"));
}
