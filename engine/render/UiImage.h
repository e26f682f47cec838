// An image as a texture a UI can draw (the editor's texture-slot thumbnails): 8 bits per channel,
// the values as they are (an sRGB file shows as it looks).
//
//   Result<std::unique_ptr<UiImage>> t = UiImage::create(resizeImage(*loadImage(path), 64, 64));
//   ImGui::Image((ImTextureID)(intptr_t)(*t)->texture(), ImVec2(64, 64));
#pragma once
#include <memory>

#include "asset/Image.h"
#include "core/Result.h"

namespace scree {

class UiImage {
public:
    static Result<std::unique_ptr<UiImage>> create(const Image& image);  // needs a current GL context
    ~UiImage();
    UiImage(const UiImage&) = delete;
    UiImage& operator=(const UiImage&) = delete;
    unsigned texture() const { return mTexture; }
    int width() const { return mWidth; }
    int height() const { return mHeight; }

private:
    UiImage() = default;
    unsigned mTexture = 0;
    int mWidth = 0, mHeight = 0;
};

}  // namespace scree
