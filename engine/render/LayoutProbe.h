// A check of the one GPU layout (render/InstanceLayout.h): packs one row as the instance buffer
// does, reads it back on the GPU through the generated loader (a compute shader calls
// readInstanceParams(0), shaders/layout_probe.comp) and returns every field's components in the
// layout's order, then the model matrix (16 floats by columns) and the normal matrix (9) the
// shaders rebuild from the packed transform. A test compares them with what the CPU meant to put
// there, field by field.
//
//   Result<std::vector<float>> got = readBackInstanceParams(columns);  // a GL context is current
#pragma once
#include <string>
#include <vector>

#include "core/Result.h"
#include "render/InstanceLayout.h"

namespace scree {

Result<std::vector<float>> readBackInstanceParams(const gpu::InstanceColumns& in, const std::string& shaderDir = "");

}  // namespace scree
