// Fuzzes image loading through OpenImageIO (PNG, EXR, TIFF chosen by the first byte). OIIO
// reads files, so each input goes to a file in /dev/shm (memory) first.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <OpenImageIO/imageio.h>

#include "asset/Image.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // One thread: OIIO's pool start-up would dominate each tiny input.
    OIIO::attribute("threads", 1);
    OIIO::attribute("exr_threads", 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1) return 0;
    static const char* exts[] = {".png", ".exr", ".tif"};
    static const std::string base = "/dev/shm/scree_fuzz_" + std::to_string(::getpid());
    std::string path = base + exts[data[0] % 3];
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    scree::Result<scree::Image> img = scree::loadImage(path);
    std::remove(path.c_str());
    if (!img) {
        if (img.error().find('\n') != std::string::npos) std::abort();
        return 0;
    }
    if (img->pixels.size() != size_t(img->width) * img->height * img->channels) std::abort();
    for (float v : img->pixels)
        if (!std::isfinite(v)) std::abort();
    return 0;
}
