// Heightmaps as images, read and written with OpenImageIO: 16-bit greyscale PNG or TIFF, or float
// EXR. One pixel is one post, so an N×N image is an N-post field (N - 1) * metresPerPixel metres
// wide. Grey 0 is minHeight and full scale (65535 in 16 bits, 1.0 in a float EXR) is maxHeight,
// linearly between. Image row 0 is post row j = 0 (z = -size/2) and column 0 is i = 0 (x = -size/2):
// a top-down map with +X to the right and +Z down the image.
//
//   HeightmapImport range;
//   Status s = saveHeightmap("terrain.png", field, {}, &range);   // range: what re-imports it
//   Result<Heightfield> h = loadHeightmap("terrain.png", range);
//   if (!h) { std::fprintf(stderr, "error: %s\n", h.error().c_str()); return 2; }
#pragma once
#include <cmath>
#include <string>

#include "core/Result.h"
#include "terrain/Heightfield.h"

namespace scree {

struct HeightmapImport {
    float metresPerPixel = 1.f;  // post spacing
    float minHeight = 0.f;       // metres at grey 0
    float maxHeight = 100.f;     // metres at full scale
    bool operator==(const HeightmapImport&) const = default;
};

// Square images from 2×2 to kMaxTerrainResolution² only. An image with colour or alpha
// channels gives its channel 0 (red, or grey). 8-bit images load too, with 256 levels (terraces).
// EXR values are not clamped: 1.5 is half a range above maxHeight. Errors are one line
// "<path>: <what is wrong>": missing or unreadable file, bad size or shape, NaN/Inf, bad range.
Result<Heightfield> loadHeightmap(const std::string& path, const HeightmapImport& import);

struct HeightmapExport {
    int bits = 16;          // PNG/TIFF: 16 or 8. EXR is always 32-bit float (half float keeps 11
                            // bits: 5 cm steps on a 100 m mountain)
    float minHeight = NAN;  // metres written as grey 0; NAN: the field's own minimum
    float maxHeight = NAN;  // metres written as full scale; NAN: the field's own maximum
};

// Writes atomically (core/FileIO.h). PNG/TIFF clamp heights outside [minHeight, maxHeight]; EXR
// keeps them (values below 0 or above 1). A flat field is written as 0 with a range 1 m tall.
// `usedRange`, when given, receives the metresPerPixel and heights that re-import the file.
Status saveHeightmap(const std::string& path, const Heightfield& field, const HeightmapExport& exp = {},
                     HeightmapImport* usedRange = nullptr);

}  // namespace scree
