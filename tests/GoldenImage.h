// Golden-image comparison for snapshot tests (filament/Magnum style): compares with OpenImageIO
// under an explicit tolerance; on failure writes NAME.actual.png and NAME.diff.png next to the
// golden. With SCREE_UPDATE_GOLDEN=1 the actual image replaces the golden (look at it before
// committing: tools/update-goldens.sh).
#pragma once
#include <string>

#include "asset/Image.h"

namespace scree::test {

struct GoldenTolerance {
    float failThreshold = 0.08f;      // a channel differing more than this fails the pixel
    float maxFailingFraction = 0.005f;// at most this share of pixels may fail
    float maxMeanError = 0.01f;       // mean absolute error over all channels
};

// `srgb8` is the 8-bit sRGB image as it would be written to PNG. Returns "" on pass, else why.
std::string compareWithGolden(const Image& srgb8, const std::string& name, const GoldenTolerance& tol);

}  // namespace scree::test
