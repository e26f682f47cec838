// What a user gets on disk: PNG is 8-bit sRGB after exposure and the tone curve; EXR is linear
// half float with the exposure applied and no tone curve. Files are written, then read back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "asset/Image.h"
#include "render/Output.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {
fs::path tempFile(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("scree_output_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / name;
}
// A 4x2 linear image: 0, 0.002, 0.18, 0.5 / 1, 2, 8, 0.05, on every channel (blue a little lower).
Image ramp() {
    const float v[8] = {0.f, 0.002f, 0.18f, 0.5f, 1.f, 2.f, 8.f, 0.05f};
    Image img(4, 2, 4);
    for (int i = 0; i < 8; ++i) {
        float* p = img.at(i % 4, i / 4);
        p[0] = p[1] = v[i];
        p[2] = v[i] * 0.5f;
        p[3] = 1.f;
    }
    return img;
}
}  // namespace

TEST(Output, SrgbTransferMatchesTheStandard) {
    // IEC 61966-2-1: linear segment below 0.0031308, then 1.055 v^(1/2.4) - 0.055.
    EXPECT_NEAR(linearToSrgb(0.5f), 0.735357f, 1e-5f);
    EXPECT_NEAR(linearToSrgb(0.18f), 0.461356f, 1e-5f);
    EXPECT_NEAR(linearToSrgb(0.002f), 0.02584f, 1e-5f);
    EXPECT_FLOAT_EQ(linearToSrgb(1.f), 1.f);
    EXPECT_FLOAT_EQ(linearToSrgb(2.f), 1.f);
    EXPECT_FLOAT_EQ(linearToSrgb(0.f), 0.f);
    for (float v : {0.001f, 0.02f, 0.3f, 0.9f}) EXPECT_NEAR(srgbToLinear(linearToSrgb(v)), v, 1e-5f);
}

TEST(Output, AcesCurveIsNarkowiczsFit) {
    // 0.6 v (2.51 0.6v + 0.03) / (0.6v (2.43 0.6v + 0.59) + 0.14), clamped: values worked by hand.
    EXPECT_FLOAT_EQ(tonemap(Tonemap::Aces, 0.f), 0.f);
    EXPECT_NEAR(tonemap(Tonemap::Aces, 0.18f), 0.14012f, 2e-4f);
    EXPECT_NEAR(tonemap(Tonemap::Aces, 1.f), 0.67329f, 2e-4f);
    EXPECT_NEAR(tonemap(Tonemap::Aces, 4.f), 0.93421f, 2e-4f);
    EXPECT_FLOAT_EQ(tonemap(Tonemap::Aces, 1000.f), 1.f);
    EXPECT_FLOAT_EQ(tonemap(Tonemap::None, 0.37f), 0.37f);
    float last = -1.f;  // monotonic
    for (float v = 0.f; v < 20.f; v += 0.01f) {
        EXPECT_GE(tonemap(Tonemap::Aces, v), last);
        last = tonemap(Tonemap::Aces, v);
    }
}

TEST(Output, PngIsExposureThenToneCurveThenSrgbIn8Bits) {
    const Image lin = ramp();
    for (Tonemap op : {Tonemap::Aces, Tonemap::None})
        for (float exposure : {1.f, 0.5f, 2.f}) {
            const fs::path f = tempFile("ramp.png");
            ASSERT_TRUE(saveRender(f.string(), lin, exposure, op));
            Result<Image> back = loadImage(f.string());
            ASSERT_TRUE(back) << back.error();
            ASSERT_EQ(back->channels, 3);  // RGB: every pixel is opaque
            ASSERT_EQ(back->width, 4);
            ASSERT_EQ(back->height, 2);
            for (int y = 0; y < 2; ++y)
                for (int x = 0; x < 4; ++x)
                    for (int c = 0; c < 3; ++c) {
                        const float want = std::round(linearToSrgb(tonemap(op, lin.at(x, y)[c] * exposure)) * 255.f) / 255.f;
                        ASSERT_FLOAT_EQ(back->at(x, y)[c], want) << x << "," << y << " channel " << c;
                    }
        }
    // Known codes: linear 0.5 without a tone curve is sRGB 188; 0.18 is 118.
    const fs::path f = tempFile("grey.png");
    ASSERT_TRUE(saveRender(f.string(), ramp(), 1.f, Tonemap::None));
    Image back = *loadImage(f.string());
    EXPECT_FLOAT_EQ(back.at(3, 0)[0] * 255.f, 188.f);
    EXPECT_FLOAT_EQ(back.at(2, 0)[0] * 255.f, 118.f);
    fs::remove_all(f.parent_path());
}

TEST(Output, ExrIsLinearHalfFloatWithExposureAndNoToneCurve) {
    const fs::path f = tempFile("ramp.exr");
    const Image lin = ramp();
    ASSERT_TRUE(saveRender(f.string(), lin, 2.f, Tonemap::Aces));
    Result<Image> back = loadImage(f.string());
    ASSERT_TRUE(back) << back.error();
    ASSERT_EQ(back->channels, 3);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 3; ++c) {
                const float want = lin.at(x, y)[c] * 2.f;  // 16 > 1: no clamp, no curve
                ASSERT_NEAR(back->at(x, y)[c], want, want * 1e-3f + 1e-6f) << x << "," << y;
            }
    fs::remove_all(f.parent_path());
}
