// Internal to render/: the one declaration of what an instance's GPU row holds
// (docs/ARCHITECTURE.md, "One GPU layout"). Its fields are every deposit parameter whose table row
// has prop::kGpu (deposit/DepositParams.cpp), in table order, then the values derived from them
// and from the preset (listed in InstanceLayout.cpp); each is placed, first fit, into the row's
// vec4 groups. From this one list come the CPU packing (InstanceBuffer), the row fields each
// group answers to (what an edit uploads), and the GLSL the shaders include — the struct, its
// loaders and the flat varyings (instanceLayoutGlsl(), served by the ShaderLibrary as
// "instance_layout.glsl"). A new animatable parameter is its DepositParams field, its table row
// (with kGpu) and its use in the shader: a free slot or a new group comes by itself.
//
//   const InstanceLayout& L = instanceLayout();
//   L.groupCount();                      // 11 vec4 groups a row today
//   const GpuField* f = L.find("coverage");   // group 0, offset 0, 1 component
#pragma once
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "deposit/Preset.h"

namespace scree::gpu {

// One row's inputs: what the packing of any field needs.
struct InstanceColumns {
    glm::mat4 model;
    DepositParams params;
    int preset = 0;                 // texture array layer
    DepositMapping mapping = DepositMapping::Uv;
    glm::vec3 packedColor{1.f};     // the preset's colouriser (merged form)
    int shelterMap = -1;
};

struct GpuField {
    std::string name;         // the GLSL member: a parameter's name in camelCase ("shadowWidth"), or a derived value's
    int components = 1;       // 1 to 4
    int group = 0, offset = 0;// where it sits: vec4 group `group`, from component `offset`
    int param = -1;           // the deposit parameter it carries as it is (depositProperties() index); -1: derived
    uint64_t fields = 0;      // the row fields (world/World.h rowfield) it changes with
    void (*derive)(const InstanceColumns& in, float* out) = nullptr;  // derived values
    const char* help = "";
    std::string glslType() const;  // float, vec2, vec3, vec4
};

class InstanceLayout {
public:
    const std::vector<GpuField>& fields() const { return mFields; }
    int groupCount() const { return mGroups; }
    const GpuField* find(const std::string& name) const;
    // The groups (bit g) whose values change with any of the row fields `rowFields`.
    uint32_t groupsOf(uint64_t rowFields) const;
    // One field's components from a row's inputs (its parameter as the shader wants it, or its derivation).
    void value(const GpuField& f, const InstanceColumns& in, float out[4]) const;
    // Group `g` of a row (every field in it).
    void packGroup(int g, const InstanceColumns& in, glm::vec4& out) const;
    // The GLSL of the layout (instance_layout.glsl): InstanceParams, unpackInstanceParams(),
    // readInstanceParams(i), and the macros for the flat varyings.
    std::string glsl() const;

private:
    friend const InstanceLayout& instanceLayout();
    // How a field is packed, by group: its parameter read at a byte offset of DepositParams (the
    // hot path of an edit's upload: 10^5 rows), or its derivation.
    struct Op {
        enum Kind : uint8_t { Floats, Int, Direction, Derived } kind;
        uint8_t components, offset;
        uint32_t source;  // byte offset in DepositParams
        void (*derive)(const InstanceColumns&, float*);
    };
    std::vector<GpuField> mFields;
    std::vector<std::vector<Op>> mOps;  // per group
    int mGroups = 0;
};

const InstanceLayout& instanceLayout();

// The instance buffer's columns: the model matrix (4 vec4 a row), the normal matrix (3 vec4 a
// row), then one vec4 a row per group.
constexpr int kModelVec4 = 4, kNormalVec4 = 3;
inline int vec4PerRow() { return kModelVec4 + kNormalVec4 + instanceLayout().groupCount(); }
inline size_t modelBase() { return 0; }
inline size_t normalBase(size_t capacity) { return size_t(kModelVec4) * capacity; }
inline size_t groupBase(int g, size_t capacity) { return size_t(kModelVec4 + kNormalVec4 + g) * capacity; }

}  // namespace scree::gpu
