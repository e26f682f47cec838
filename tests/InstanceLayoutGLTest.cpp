// The one GPU layout (render/InstanceLayout.h): the shader and the CPU agree on where every
// parameter sits. A row packed on the CPU is read back through the generated GLSL loader on the
// GPU, and every field's components must be the values the CPU meant, by name — each deposit
// parameter from its own table row, each derived value from its formula.
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <set>

#include "GlTest.h"
#include "render/LayoutProbe.h"

using namespace scree;
using namespace scree::test;

namespace {
// A row whose every parameter has its own value (none equal to another or to a default).
gpu::InstanceColumns distinctRow() {
    gpu::InstanceColumns in;
    // translate * Rz * Ry * Rx * scale, as instanceMatrix() builds it, with a mirror (scale.y < 0).
    in.model = glm::translate(glm::mat4(1.f), glm::vec3(1234.5f, -87.25f, 311.125f));
    in.model = glm::rotate(in.model, glm::radians(33.f), glm::vec3(0, 0, 1));
    in.model = glm::rotate(in.model, glm::radians(-71.f), glm::vec3(0, 1, 0));
    in.model = glm::rotate(in.model, glm::radians(152.f), glm::vec3(1, 0, 0));
    in.model = glm::scale(in.model, glm::vec3(0.7f, -1.9f, 2.6f));
    const PropertyTable& t = depositProperties();
    float next = 0.137f;
    for (const Property& p : t.properties) {
        auto v = [&] { return next += 0.211f; };
        PropValue value;
        switch (p.type) {
            case PropType::Int: value = int(p.hi); break;  // the profile: 1
            case PropType::Float: value = std::clamp(v(), p.lo, p.hi); break;
            case PropType::Vec2: value = glm::vec2(v(), v()); break;
            case PropType::Direction: value = glm::vec3(v(), v(), -v()); break;
            default: value = glm::clamp(glm::vec3(v(), v(), v()), glm::vec3(p.lo), glm::vec3(p.hi)); break;
        }
        Status s = setValue(p, &in.params, value);
        EXPECT_TRUE(s) << p.name << ": " << s.error();
    }
    in.params.textureRotation = 37.f;
    in.preset = 3;
    in.mapping = DepositMapping::Triplanar;
    in.packedColor = glm::vec3(0.9f, 0.8f, 0.7f);
    in.shelterMap = 2;
    return in;
}

// What the shader should read for a field, computed here (not by the layout).
std::vector<float> expected(const gpu::GpuField& f, const gpu::InstanceColumns& in) {
    if (f.param >= 0) {
        const Property& p = depositProperties().properties[size_t(f.param)];
        const PropValue v = getValue(p, &in.params);
        if (const float* x = std::get_if<float>(&v)) return {*x};
        if (const int* x = std::get_if<int>(&v)) return {float(*x)};
        if (const glm::vec2* x = std::get_if<glm::vec2>(&v)) return {x->x, x->y};
        glm::vec3 x = std::get<glm::vec3>(v);
        if (p.type == PropType::Direction) x = glm::normalize(x);
        return {x.x, x.y, x.z};
    }
    const float a = glm::radians(in.params.textureRotation);
    if (f.name == "depositXform") return {in.params.depositTiling * std::cos(a), in.params.depositTiling * std::sin(a), std::cos(a), std::sin(a)};
    if (f.name == "presetLayer") return {float(in.preset)};
    if (f.name == "mapping") return {in.mapping == DepositMapping::Triplanar ? 1.f : 0.f};
    if (f.name == "packedColor") {
        const glm::vec3 c = in.params.depositColor * in.packedColor;
        return {c.x, c.y, c.z};
    }
    if (f.name == "shelterMap") return {float(in.shelterMap)};
    ADD_FAILURE() << "a derived field the test does not know: " << f.name;
    return std::vector<float>(size_t(f.components), 0.f);
}
}  // namespace

TEST(InstanceLayout, EveryGpuParameterHasOneSlotAndNoTwoFieldsShareAComponent) {
    const gpu::InstanceLayout& L = gpu::instanceLayout();
    std::set<int> params;
    std::set<std::pair<int, int>> used;
    for (const gpu::GpuField& f : L.fields()) {
        if (f.param >= 0) { EXPECT_TRUE(params.insert(f.param).second) << f.name << " twice"; }
        EXPECT_GE(f.components, 1);
        EXPECT_LE(f.offset + f.components, 4) << f.name << " runs past its group";
        EXPECT_LT(f.group, L.groupCount());
        EXPECT_EQ(f.half, L.groupIsHalf(f.group)) << f.name << " in a group of the other kind";
        if (f.param >= 0) {
            EXPECT_EQ(f.half, !(depositProperties().properties[size_t(f.param)].flags & prop::kGpuFloat)) << f.name;
        }
        for (int c = 0; c < f.components; ++c) EXPECT_TRUE(used.insert({f.group, f.offset + c}).second) << f.name << " overlaps another field";
    }
    const PropertyTable& t = depositProperties();
    for (size_t i = 0; i < t.size(); ++i)
        EXPECT_EQ(params.count(int(i)) > 0, (t.properties[i].flags & prop::kGpu) != 0) << t.properties[i].name;
    // A coverage edit still uploads one vec4 a row; a move, the two transform columns.
    EXPECT_EQ(__builtin_popcount(L.columnsOf(1ull << t.indexOf("coverage"))), 1);
    EXPECT_EQ(L.columnsOf(rowfield::kTransform), 3u);
    // No two groups share a component of a column, and a row is the transform and the groups' columns.
    std::set<std::pair<int, int>> parts;
    std::set<int> columns;
    for (int g = 0; g < L.groupCount(); ++g) {
        columns.insert(L.columnOf(g));
        EXPECT_GE(L.columnOf(g), gpu::kTransformColumns);
        EXPECT_LT(L.columnOf(g), L.columnCount());
        EXPECT_TRUE(parts.insert({L.columnOf(g), L.partOf(g)}).second) << "group " << g;
        if (!L.groupIsHalf(g)) {
            EXPECT_TRUE(parts.insert({L.columnOf(g), 1}).second) << "a float group shares its column";
        }
    }
    EXPECT_EQ(int(columns.size()), L.columnCount() - gpu::kTransformColumns) << "a column no group uses";
    EXPECT_LE(gpu::vec4PerRow() * 16, 144) << "the packed row grew";
    // The generated GLSL reads each field where the CPU packs it.
    const std::string glsl = L.glsl();
    for (const gpu::GpuField& f : L.fields()) {
        const std::string line = "p." + f.name + " = g" + std::to_string(f.group) + "." + std::string("xyzw").substr(size_t(f.offset), size_t(f.components)) + ";";
        EXPECT_NE(glsl.find(line), std::string::npos) << line;
    }
}

TEST_F(GL, TheShaderReadsEveryInstanceParameterWhereTheCpuPacksIt) {
    const gpu::InstanceColumns in = distinctRow();
    Result<std::vector<float>> got = readBackInstanceParams(in, SCREE_SHADER_SOURCE_DIR);
    ASSERT_TRUE(got) << got.error();
    size_t k = 0;
    for (const gpu::GpuField& f : gpu::instanceLayout().fields()) {
        const std::vector<float> want = expected(f, in);
        ASSERT_EQ(int(want.size()), f.components) << f.name;
        // A float exactly; a half float to its 11 significant bits (round to nearest: 2^-11 of the value).
        for (int c = 0; c < f.components; ++c, ++k) {
            ASSERT_LT(k, got->size());
            const float w = want[size_t(c)];
            const float tol = f.half ? std::ldexp(std::fabs(w), -11) + 1e-7f : 1e-6f * std::max(1.f, std::fabs(w));
            EXPECT_NEAR((*got)[k], w, tol) << f.name << "[" << c << "]" << (f.half ? " (half)" : "");
        }
    }
    // The model and normal matrices the shaders rebuild from the packed transform: the
    // translation exact, the rotation to its 20-bit components (1e-6; allowed 2e-6 a unit).
    ASSERT_EQ(k + 25, got->size());
    const glm::mat3 normal = glm::inverseTranspose(glm::mat3(in.model));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR((*got)[k + size_t(c * 4 + r)], in.model[c][r], c == 3 ? 1e-6f * std::fabs(in.model[c][r]) : 2e-5f) << "model[" << c << "][" << r << "]";
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR((*got)[k + 16 + size_t(c * 3 + r)], normal[c][r], 2e-5f) << "normal[" << c << "][" << r << "]";
    // The CPU's own reading of the transform (what a test or a tool compares with) agrees too.
    glm::vec4 c0, c1;
    gpu::packTransform(in.model, c0, c1);
    const glm::mat4 back = gpu::unpackTransform(c0, c1);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(back[c][r], (*got)[k + size_t(c * 4 + r)], 2e-5f * std::max(1.f, std::fabs(back[c][r])));
}
