// Internal to export/: what LevelExport.cpp, InstanceTable.cpp and ExportRead.cpp share.
#pragma once
#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <string>
#include <utility>

#include "asset/Image.h"
#include "core/Property.h"
#include "deposit/DepositParams.h"
#include "world/World.h"

namespace scree {

// Components of a deposit parameter's type (Vec2 2, colours and directions 3, the rest 1).
int exportComponentsOf(PropType t);
// Parameter i of `p` as floats, as the shader reads it: profile as a float, the direction unit
// exactly as render/InstanceLayout.cpp uploads it. Returns the component count.
int exportParamValues(size_t i, const DepositParams& p, float out[3]);
// T, R, S of a world matrix (no shear: Scree composes T * R * S); a mirror goes into S.x.
void exportDecompose(const glm::mat4& m, glm::vec3& t, glm::quat& r, glm::vec3& s);
// An image as a PNG (8 bits a channel), through stb_image_write.
std::string exportEncodePng(const Image& img);
// The file's own bytes when it is a PNG or a JPEG (what the renderer loaded: exact, and no
// re-encoding) with its MIME type; else the image as a PNG.
std::pair<std::string, const char*> exportImageBytes(const std::string& path, const Image& img);
// A PNG file's width and height from its header; (0, 0) when it is not a readable PNG.
glm::ivec2 exportPngSize(const std::string& path);
// The rows of the table that are rocks (the terrain's row left out).
inline size_t exportRockRows(const InstanceTable& t) { return t.hasTerrain ? t.size() - 1 : t.size(); }

}  // namespace scree
