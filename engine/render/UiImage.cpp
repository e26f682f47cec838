#include "render/UiImage.h"

#include <algorithm>
#include <cmath>
#include <epoxy/gl.h>
#include <vector>

namespace scree {

Result<std::unique_ptr<UiImage>> UiImage::create(const Image& img) {
    if (img.empty() || img.width < 1 || img.height < 1 || img.channels < 1) return makeError("an empty image");
    std::vector<unsigned char> rgba(size_t(img.width) * size_t(img.height) * 4);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float* p = img.at(x, y);
            unsigned char* q = &rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
            for (int c = 0; c < 4; ++c) {
                float v = c < 3 ? p[img.channels >= 3 ? c : 0] : (img.channels == 4 ? p[3] : 1.f);
                q[c] = (unsigned char)std::lround(std::clamp(v, 0.f, 1.f) * 255.f);
            }
        }
    std::unique_ptr<UiImage> u(new UiImage());
    glCreateTextures(GL_TEXTURE_2D, 1, &u->mTexture);
    glTextureStorage2D(u->mTexture, 1, GL_RGBA8, img.width, img.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(u->mTexture, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glTextureParameteri(u->mTexture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(u->mTexture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    u->mWidth = img.width;
    u->mHeight = img.height;
    return u;
}

UiImage::~UiImage() {
    if (mTexture) glDeleteTextures(1, &mTexture);
}

}  // namespace scree
