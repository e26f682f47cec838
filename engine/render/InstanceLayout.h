// Internal to render/: the one declaration of what an instance's GPU row holds
// (docs/ARCHITECTURE.md, "One GPU layout"). Its fields are every deposit parameter whose table row
// has prop::kGpu (deposit/DepositParams.cpp), in table order, then the values derived from them
// and from the preset (listed in InstanceLayout.cpp); each is placed, first fit, into a group of
// four components — a float group, or a half-float group for the fields without prop::kGpuFloat
// (two half groups share one vec4 column of the buffer). From this one list come the CPU packing
// (InstanceBuffer), the columns each row field's edit uploads, and the GLSL the shaders include —
// the struct, its loaders and the flat varyings (instanceLayoutGlsl(), served by the ShaderLibrary
// as "instance_layout.glsl"). A new animatable parameter is its DepositParams field, its table
// row (with kGpu) and its use in the shader: a free slot or a new group comes by itself.
//
// A row is packed (issue 23, "leaner rows"): 2 vec4 columns of transform — the translation and
// scale as floats, the rotation quaternion in 64 bits — then the groups' columns: 144
// bytes a row (9 columns) where the matrices and float groups took 288.
//
//   const InstanceLayout& L = instanceLayout();
//   L.groupCount();                      // 11 groups of four components a row today
//   const GpuField* f = L.find("coverage");   // group 0, offset 0, 1 component, half
//   L.columnsOf(rowfield bits);          // the buffer columns an edit of those fields uploads
#pragma once
#include <array>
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
    int group = 0, offset = 0;// where it sits: group `group`, from component `offset`
    bool half = false;        // a half float on the GPU (its group is a half group)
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
    bool groupIsHalf(int g) const { return mGroupColumn[size_t(g)].half; }
    // The buffer column (kTransformColumns and on) group `g` lives in, and its half (0: .xy, 1: .zw)
    // for a half group.
    int columnOf(int g) const { return mGroupColumn[size_t(g)].column; }
    int partOf(int g) const { return mGroupColumn[size_t(g)].part; }
    int columnCount() const { return mColumns; }  // the transform's and the groups'
    const GpuField* find(const std::string& name) const;
    // The groups (bit g) whose values change with any of the row fields `rowFields`.
    uint32_t groupsOf(uint64_t rowFields) const;
    // The buffer columns (bit c) an edit of `rowFields` rewrites (the transform's with kTransform).
    uint32_t columnsOf(uint64_t rowFields) const;
    // Column `c` (a group column) of a row: a float group as it is, or two half groups' eight
    // halves as four uints (the bits stored in the vec4).
    void packColumn(int c, const InstanceColumns& in, glm::vec4& out) const;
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
    struct Place {
        int column = 0, part = 0;
        bool half = false;
    };
    std::vector<Place> mGroupColumn;           // per group
    std::vector<std::array<int, 2>> mColumnGroups;  // per column: its groups (-1: none)
    int mGroups = 0, mColumns = 0;
};

const InstanceLayout& instanceLayout();

// The instance buffer's columns, each `capacity` vec4 long: the transform (column 0: translation,
// scale.x; column 1: the rotation quaternion's 64 bits, scale.y, scale.z), then the groups'
// columns (InstanceLayout::columnOf).
constexpr int kTransformColumns = 2;
inline int vec4PerRow() { return instanceLayout().columnCount(); }
inline size_t columnBase(int c, size_t capacity) { return size_t(c) * capacity; }
// A model matrix (translate * rotate * scale, as instanceMatrix() builds it; a mirror is a
// negative scale.x) as the two transform columns, and what the shader rebuilds from them.
void packTransform(const glm::mat4& model, glm::vec4& c0, glm::vec4& c1);
glm::mat4 unpackTransform(const glm::vec4& c0, const glm::vec4& c1);

}  // namespace scree::gpu
