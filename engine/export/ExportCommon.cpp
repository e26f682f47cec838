// What the export's files share: the deposit parameters as the shader reads them, a row's T, R, S,
// the images as bytes.
#include "export/ExportCommon.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <cstring>
#include <glm/gtc/quaternion.hpp>

#include "core/FileIO.h"

namespace scree {

// ---- images -----------------------------------------------------------------------------

static void pngWrite(void* context, void* data, int size) { static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size)); }

std::string exportEncodePng(const Image& img) {
    std::vector<uint8_t> bytes(img.pixels.size());
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(std::lround(std::clamp(img.pixels[i], 0.f, 1.f) * 255.f));
    std::string out;
    stbi_write_png_to_func(pngWrite, &out, img.width, img.height, img.channels, bytes.data(), img.width * img.channels);
    return out;
}

// The file's own bytes when it is a PNG or a JPEG (what the renderer loaded: exact, and no
// re-encoding); else the image as a PNG.
std::pair<std::string, const char*> exportImageBytes(const std::string& path, const Image& img) {
    if (!path.empty()) {
        Result<std::string> bytes = readTextFile(path, size_t(256) << 20);
        if (bytes && bytes->size() > 8) {
            if (bytes->compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) return {std::move(*bytes), "image/png"};
            if (uint8_t((*bytes)[0]) == 0xFF && uint8_t((*bytes)[1]) == 0xD8) return {std::move(*bytes), "image/jpeg"};
        }
    }
    return {exportEncodePng(img), "image/png"};
}

// A PNG file's width and height from its header; (0, 0) when it is not a readable PNG.
glm::ivec2 exportPngSize(const std::string& path) {
    if (path.empty()) return glm::ivec2(0);
    std::ifstream in(path, std::ios::binary);
    unsigned char h[24] = {};
    if (!in.read(reinterpret_cast<char*>(h), 24) || std::memcmp(h, "\x89PNG\r\n\x1a\n", 8) != 0) return glm::ivec2(0);
    auto be = [&](int at) { return int((uint32_t(h[at]) << 24) | (uint32_t(h[at + 1]) << 16) | (uint32_t(h[at + 2]) << 8) | h[at + 3]); };
    return glm::ivec2(be(16), be(20));
}

int exportComponentsOf(PropType t) {
    switch (t) {
        case PropType::Vec2: return 2;
        case PropType::Vec3:
        case PropType::Color:
        case PropType::Direction: return 3;
        default: return 1;
    }
}

// Parameter i of `p` as floats (profile as a float; the direction normalised, as the shader reads it).
int exportParamValues(size_t i, const DepositParams& p, float out[3]) {
    const Property& prop = depositProperties().properties[i];
    void* at = prop.field(const_cast<DepositParams*>(&p));
    const int n = exportComponentsOf(prop.type);
    if (prop.type == PropType::Int || prop.type == PropType::Enum) {
        out[0] = float(*static_cast<const int*>(at));
    } else {
        std::memcpy(out, at, sizeof(float) * size_t(n));
        if (prop.type == PropType::Direction) {
            // Unit, exactly as the renderer uploads it (render/InstanceLayout.cpp).
            glm::vec3 d(out[0], out[1], out[2]);
            d = glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0.f, 1.f, 0.f);
            out[0] = d.x, out[1] = d.y, out[2] = d.z;
        }
    }
    return n;
}

// T, R, S of a row's world matrix (no shear: Scree composes T * R * S); a mirrored one keeps its
// mirror in the scale's x.
void exportDecompose(const glm::mat4& m, glm::vec3& t, glm::quat& r, glm::vec3& s) {
    t = glm::vec3(m[3]);
    s = glm::vec3(glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2])));
    if (glm::determinant(glm::mat3(m)) < 0.f) s.x = -s.x;
    glm::mat3 rot(glm::vec3(m[0]) / (s.x != 0.f ? s.x : 1.f), glm::vec3(m[1]) / (s.y != 0.f ? s.y : 1.f),
                  glm::vec3(m[2]) / (s.z != 0.f ? s.z : 1.f));
    r = glm::normalize(glm::quat_cast(rot));
    if (r.w < 0.f) r = -r;
}

namespace {
std::string upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
}
}  // namespace

std::string depositAttributeName(const std::string& param) {
    if (param == "direction") return "_DEPOSIT_DIRECTION";
    return "_" + upper(param);
}

}  // namespace scree
