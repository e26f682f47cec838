// Golden-image comparison for snapshot tests (filament/Magnum style): an explicit tolerance; on
// failure NAME.actual.png and NAME.diff.png are written next to the golden. With
// SCREE_UPDATE_GOLDEN=1 the actual image replaces the golden (look at it before committing:
// tools/update-goldens.sh).
//
// The tolerance is tight on purpose: llvmpipe renders the same scene byte-identically run after
// run (and with any LP_NUM_THREADS) on one machine, so no pixel may move by more than 8 steps of
// 255 and the mean error must stay under half a step: rounding noise passes, a global shift of two
// steps fails, and so does a single rock shaded black or magenta, even one pixel wide
// (GoldenGLTest checks both with patched copies of the render). A GPU gives other pixels: goldens
// are llvmpipe's, the reference renderer (docs/ARCHITECTURE.md, "Tests").
#pragma once
#include <string>

#include "asset/Image.h"
#include "core/Result.h"
#include "scene/Scene.h"

namespace scree::test {

struct GoldenTolerance {
    float failThreshold = 8.f / 255.f;  // a pixel fails when one of its channels differs by more
    int maxFailingPixels = 0;           // at most this many pixels may fail
    double maxMeanError = 0.002;        // mean absolute error over all channels (half an 8-bit step)
};

struct Comparison {
    int failingPixels = 0;
    double meanError = 0.0, maxError = 0.0;
    bool passed = false;
    std::string summary;  // "3 pixels over 0.031 (allowed 2), mean error 0.00012 (allowed 0.0005), max 0.9"
};

// Both images the same size and channel count (else a failed comparison saying so).
Comparison compareImages(const Image& actual, const Image& expected, const GoldenTolerance& tol);

// `srgb8` is the image as written to PNG (8-bit sRGB, read back). Returns "" on pass, else why.
std::string compareWithGolden(const Image& srgb8, const std::string& name, const GoldenTolerance& tol = {});

// A linear render encoded exactly as the tools write it (saveRender into a temporary PNG: exposure,
// tone curve, sRGB transfer, 8 bits) and read back from the file.
Result<Image> encodeAsPng(const Image& linear, float exposure, Tonemap op);

}  // namespace scree::test
