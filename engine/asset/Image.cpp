#include "asset/Image.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>

#include "core/FileIO.h"

namespace scree {
namespace {
// Messages quote file contents (attribute names, library text): control bytes become spaces so
// an error stays one printable line.
std::string oneLine(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}
}  // namespace

float linearToSrgb(float v) {
    v = std::clamp(v, 0.f, 1.f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}
float srgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {
// libpng (inside OpenImageIO) prints its complaints straight to stderr, which would break the
// one-line error contract. While an image is read, stderr goes to a temporary file; what was
// printed is folded into our message when the read fails. Image loading is single-threaded.
class StderrCapture {
public:
    StderrCapture() {
        std::fflush(stderr);
        mFile = std::tmpfile();
        if (!mFile) return;
        mSaved = ::dup(2);
        if (mSaved >= 0) ::dup2(::fileno(mFile), 2);
    }
    ~StderrCapture() { restore(); }
    std::string restore() {
        std::string text;
        if (mSaved >= 0) {
            std::fflush(stderr);
            ::dup2(mSaved, 2);
            ::close(mSaved);
            mSaved = -1;
        }
        if (mFile) {
            std::rewind(mFile);
            char buf[512];
            size_t n = std::fread(buf, 1, sizeof buf - 1, mFile);
            text.assign(buf, n);
            std::fclose(mFile);
            mFile = nullptr;
        }
        return oneLine(text);
    }

private:
    FILE* mFile = nullptr;
    int mSaved = -1;
};

// OpenEXR sizes its tables from the header's data window before any check of ours can run: a
// corrupt header claiming a huge window made it take 2 GB inside ImageInput::open (found by
// fuzz_image). So EXR headers are read here first and absurd windows refused.
std::string checkExrHeader(const std::string& path) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return {};
    unsigned char buf[65536];
    size_t n = std::fread(buf, 1, sizeof buf, f);
    std::fclose(f);
    if (n < 8 || !(buf[0] == 0x76 && buf[1] == 0x2f && buf[2] == 0x31 && buf[3] == 0x01)) return {};  // not EXR
    size_t pos = 8;
    auto readCString = [&](std::string& out) {
        size_t start = pos;
        while (pos < n && buf[pos] != 0 && pos - start < 256) ++pos;
        if (pos >= n || buf[pos] != 0) return false;
        out = oneLine(std::string(reinterpret_cast<const char*>(buf + start), pos - start));
        ++pos;
        return true;
    };
    auto i32 = [&](size_t at) {
        return int32_t(uint32_t(buf[at]) | uint32_t(buf[at + 1]) << 8 | uint32_t(buf[at + 2]) << 16 | uint32_t(buf[at + 3]) << 24);
    };
    const bool wholeFile = n < sizeof buf;  // past our buffer we cannot judge: leave it to OpenEXR
    while (pos < n && buf[pos] != 0) {
        std::string name, type;
        if (!readCString(name) || !readCString(type) || pos + 4 > n) return wholeFile ? "corrupt OpenEXR header" : "";
        int32_t size = i32(pos);
        pos += 4;
        if (size < 0) return "corrupt OpenEXR header (attribute '" + name + "')";
        if (pos + size_t(size) > n) return wholeFile ? "corrupt OpenEXR header (attribute '" + name + "' runs past the end)" : "";
        if ((name == "dataWindow" || name == "displayWindow") && type == "box2i" && size == 16) {
            int64_t w = int64_t(i32(pos + 8)) - i32(pos) + 1, h = int64_t(i32(pos + 12)) - i32(pos + 4) + 1;
            if (w <= 0 || h <= 0 || w > kMaxImageDimension || h > kMaxImageDimension || uint64_t(w) * uint64_t(h) > kMaxImagePixels)
                return "OpenEXR " + name + " of " + std::to_string(w) + "x" + std::to_string(h) + " is outside the limit (" +
                       std::to_string(kMaxImageDimension) + " per side, " + std::to_string(kMaxImagePixels) + " pixels)";
        }
        pos += size_t(size);
    }
    return {};
}

std::string withDetail(const std::string& oiio, const std::string& captured) {
    std::string s = oneLine(oiio);
    if (!captured.empty() && s.find(captured) == std::string::npos) s += s.empty() ? captured : "; " + captured;
    return s.empty() ? "unknown reason" : s;
}
}  // namespace

Result<Image> loadImage(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return makeError(path + ": file not found");
    if (std::filesystem::is_directory(path, ec)) return makeError(path + ": is a directory, not an image");
    if (std::string why = checkExrHeader(path); !why.empty()) return makeError(path + ": " + why);
    StderrCapture capture;
    // Alpha is data here (packed maps keep specular or cavity in it): read it unassociated, or
    // OpenImageIO would multiply RGB by it on load.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        std::string err = OIIO::geterror();
        return makeError(path + ": cannot read image (" + withDetail(err, capture.restore()) + ")");
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.width > kMaxImageDimension || spec.height > kMaxImageDimension ||
        size_t(spec.width) * size_t(spec.height) > kMaxImagePixels)
        return makeError(path + ": image size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         " is outside the limit (" + std::to_string(kMaxImageDimension) + " per side, " +
                         std::to_string(kMaxImagePixels) + " pixels)");
    if (spec.nchannels < 1 || spec.nchannels > 4)
        return makeError(path + ": " + std::to_string(spec.nchannels) + " channels (1 to 4 supported)");
    Image img(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data())) {
        std::string err = in->geterror();
        return makeError(path + ": corrupt image data (" + withDetail(err, capture.restore()) + ")");
    }
    capture.restore();
    for (float& v : img.pixels)
        if (!std::isfinite(v)) return makeError(path + ": image contains NaN or infinite values");
    return img;
}

Status saveImage(const std::string& path, const Image& image, const ImageSaveOptions& opts) {
    if (image.empty()) return makeError(path + ": nothing to write (empty image)");
    const std::string ext = lowerExtension(path);
    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    if (ext == ".exr") type = opts.bits == 32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF;
    else if (ext == ".png" || ext == ".tif" || ext == ".tiff") type = opts.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
    else return makeError(path + ": unsupported image extension '" + ext + "' (use .png, .exr or .tif)");

    return writeAtomicWith(path, [&](const std::string& tmp) -> Status {
        auto out = OIIO::ImageOutput::create(tmp);
        if (!out) return makeError(path + ": cannot create image writer (" + oneLine(OIIO::geterror()) + ")");
        OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
        spec.attribute("oiio:UnassociatedAlpha", 1);  // alpha is data: never divide RGB by it
        if (ext == ".png" || ext == ".tif" || ext == ".tiff") {
            // Quantise ourselves with rounding and clamping; OIIO would clamp but truncation differs.
            spec.attribute("oiio:ColorSpace", "sRGB");
        } else {
            spec.attribute("oiio:ColorSpace", "Linear");
            spec.attribute("compression", "zip");
        }
        if (!out->open(tmp, spec)) return makeError(path + ": cannot open for writing (" + oneLine(out->geterror()) + ")");
        bool ok;
        if (type == OIIO::TypeDesc::UINT8) {
            std::vector<unsigned char> q(image.pixels.size());
            for (size_t i = 0; i < q.size(); ++i)
                q[i] = static_cast<unsigned char>(std::lround(std::clamp(image.pixels[i], 0.f, 1.f) * 255.f));
            ok = out->write_image(OIIO::TypeDesc::UINT8, q.data());
        } else if (type == OIIO::TypeDesc::UINT16) {
            std::vector<unsigned short> q(image.pixels.size());
            for (size_t i = 0; i < q.size(); ++i)
                q[i] = static_cast<unsigned short>(std::lround(std::clamp(image.pixels[i], 0.f, 1.f) * 65535.f));
            ok = out->write_image(OIIO::TypeDesc::UINT16, q.data());
        } else {
            ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
        }
        if (!ok) return makeError(path + ": write failed (" + oneLine(out->geterror()) + ")");
        if (!out->close()) return makeError(path + ": write failed on close (" + oneLine(out->geterror()) + ")");
        return okStatus();
    });
}

namespace {
OIIO::ImageBuf toBuf(const Image& img) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(img.width, img.height, img.channels, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, img.pixels.data());
    return buf;
}
Image fromBuf(const OIIO::ImageBuf& buf) {
    const OIIO::ImageSpec& s = buf.spec();
    Image img(s.width, s.height, s.nchannels);
    buf.get_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, img.pixels.data());
    return img;
}
}  // namespace

Result<Image> appendChannels(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        return makeError("cannot pack a " + std::to_string(a.width) + "x" + std::to_string(a.height) + " map with a " +
                         std::to_string(b.width) + "x" + std::to_string(b.height) + " one (sizes differ)");
    OIIO::ImageBuf out = OIIO::ImageBufAlgo::channel_append(toBuf(a), toBuf(b));
    if (out.has_error()) return makeError("channel_append: " + oneLine(out.geterror()));
    return fromBuf(out);
}

Image resizeImage(const Image& src, int w, int h) {
    if (src.width == w && src.height == h) return src;
    OIIO::ImageBuf out = OIIO::ImageBufAlgo::resize(toBuf(src), "", 0.f, OIIO::ROI(0, w, 0, h, 0, 1, 0, src.channels));
    return fromBuf(out);
}

Image firstChannels(const Image& src, int channels) {
    Image out(src.width, src.height, channels);
    for (int y = 0; y < src.height; ++y)
        for (int x = 0; x < src.width; ++x)
            for (int c = 0; c < channels; ++c) out.at(x, y)[c] = src.at(x, y)[std::min(c, src.channels - 1)];
    return out;
}

}  // namespace scree
