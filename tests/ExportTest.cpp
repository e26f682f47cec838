// The level export (export/LevelExport.h): the glTF read back by tinygltf gives every rock's
// transform within 1e-5 and its deposit state exactly, at the level's time or another; the
// check refuses broken instancing; the instance table; cancelling.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/Progress.h"
#include "export/LevelExport.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;
using json = nlohmann::json;

namespace {

std::unique_ptr<World> defaultLevel() {
    Result<std::unique_ptr<World>> w = World::load(std::string(SCREE_CONTENT_DIR) + "/scenes/default.json");
    EXPECT_TRUE(w) << (w ? "" : w.error());
    return w ? std::move(*w) : nullptr;
}

size_t rockRows(const InstanceTable& t) { return t.hasTerrain ? t.size() - 1 : t.size(); }

// Parameter `name` of a row as the shader reads it (the direction normalised, profile a float).
std::vector<float> rowParam(const InstanceTable& t, size_t row, const std::string& name) {
    const DepositParams& p = t.deposit[row];
    if (name == "preset") return {float(t.preset[row])};
    const Property* prop = depositProperties().find(name.c_str());
    EXPECT_NE(prop, nullptr) << name;
    void* at = prop->field(const_cast<DepositParams*>(&p));
    switch (prop->type) {
        case PropType::Int:
        case PropType::Enum: return {float(*static_cast<int*>(at))};
        case PropType::Vec2: {
            const glm::vec2 v = *static_cast<glm::vec2*>(at);
            return {v.x, v.y};
        }
        case PropType::Direction: {
            const glm::vec3 d = *static_cast<glm::vec3*>(at);  // unit as the renderer uploads it
            const glm::vec3 v = glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0.f, 1.f, 0.f);
            return {v.x, v.y, v.z};
        }
        case PropType::Vec3:
        case PropType::Color: {
            const glm::vec3 v = *static_cast<glm::vec3*>(at);
            return {v.x, v.y, v.z};
        }
        default: return {*static_cast<float*>(at)};
    }
}

// Every row comes back once (matched by its translation), its T*R*S within 1e-5 of the world
// matrix, every deposit parameter bit for bit.
void expectRoundTrip(const World& w, const std::string& bytes) {
    Result<std::vector<ExportedInstance>> back = readExportedInstances(bytes, "export");
    ASSERT_TRUE(back) << back.error();
    const InstanceTable& t = w.table();
    ASSERT_EQ(back->size(), rockRows(t));
    std::map<std::tuple<float, float, float>, size_t> rowAt;
    for (size_t r = 0; r < rockRows(t); ++r) rowAt[{t.model[r][3].x, t.model[r][3].y, t.model[r][3].z}] = r;
    ASSERT_EQ(rowAt.size(), rockRows(t)) << "two rocks at one point: the match by position would be ambiguous";
    std::vector<int> seen(rockRows(t), 0);
    double worst = 0.0;
    for (const ExportedInstance& e : *back) {
        auto it = rowAt.find({e.translation[0], e.translation[1], e.translation[2]});
        ASSERT_NE(it, rowAt.end()) << "an exported rock at a point where the world has none";
        const size_t r = it->second;
        ++seen[r];
        const glm::quat q(e.rotation[3], e.rotation[0], e.rotation[1], e.rotation[2]);
        glm::mat4 m = glm::mat4_cast(q);
        m[0] *= e.scale[0], m[1] *= e.scale[1], m[2] *= e.scale[2];
        m[3] = glm::vec4(e.translation[0], e.translation[1], e.translation[2], 1.f);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) worst = std::max(worst, double(std::abs(m[c][k] - t.model[r][c][k])));
        ASSERT_EQ(e.params.size(), depositProperties().size() + 1);  // every parameter and the preset
        for (const auto& [name, values] : e.params) EXPECT_EQ(values, rowParam(t, r, name)) << "row " << r << " " << name;
    }
    EXPECT_LT(worst, 1e-5) << "worst matrix element error";
    for (size_t r = 0; r < seen.size(); ++r) ASSERT_EQ(seen[r], 1) << "row " << r;
}

std::string exportOf(const World& w, bool binary = true, LevelExportStats* stats = nullptr) {
    LevelExportOptions o;
    o.binary = binary;
    Result<std::string> bytes = exportLevel(w, o, stats);
    EXPECT_TRUE(bytes) << (bytes ? "" : bytes.error());
    return bytes ? *bytes : std::string();
}

}  // namespace

TEST(Export, TheDefaultLevelReadsBackRockForRock) {
    std::unique_ptr<World> w = defaultLevel();
    ASSERT_TRUE(w);
    LevelExportStats st;
    const std::string glb = exportOf(*w, true, &st);
    ASSERT_GT(glb.size(), 12u);
    EXPECT_EQ(glb.compare(0, 4, "glTF"), 0);
    EXPECT_EQ(st.instances, rockRows(w->table()));
    EXPECT_GT(st.instancedNodes, w->scene().layers.size());  // several cells per layer
    EXPECT_EQ(st.terrainChunks, 64u);                          // 512 quads a side in chunks of 64
    expectRoundTrip(*w, glb);
    Result<InstancingReport> r = checkLevelGltf(glb, "default.glb");
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(r->instances, rockRows(w->table()));
    // The level varies coverage, direction and colour per rock: those are attributes.
    for (const char* a : {"TRANSLATION", "ROTATION", "SCALE", "_COVERAGE", "_DEPOSIT_DIRECTION", "_DEPOSIT_COLOR"})
        EXPECT_NE(std::find(r->attributes.begin(), r->attributes.end(), a), r->attributes.end()) << a;
    // Each layer has one preset: a constant of its nodes, not an attribute.
    EXPECT_EQ(std::find(r->attributes.begin(), r->attributes.end(), "_PRESET"), r->attributes.end());
}

TEST(Export, AnotherTimeExportsTheLevelAsItIsThen) {
    std::unique_ptr<World> w = defaultLevel();
    ASSERT_TRUE(w);
    ASSERT_FALSE(w->scene().timeline.tracks.empty()) << "the default level animates its coverage";
    w->evaluate(0.f);
    const std::string early = exportOf(*w);
    expectRoundTrip(*w, early);
    const std::vector<float> coverageEarly = rowParam(w->table(), 0, "coverage");
    w->evaluate(w->scene().timeline.duration);
    const std::string late = exportOf(*w);
    expectRoundTrip(*w, late);
    EXPECT_NE(early, late);
    // Something the timeline moves differs between the two exports (coverage of some rock).
    bool differs = false;
    Result<std::vector<ExportedInstance>> a = readExportedInstances(early, "early"), b = readExportedInstances(late, "late");
    ASSERT_TRUE(a && b);
    for (size_t i = 0; i < a->size() && !differs; ++i) differs = (*a)[i].params != (*b)[i].params;
    EXPECT_TRUE(differs);
    (void)coverageEarly;
}

TEST(Export, TheTextFormReadsBackTheSame) {
    std::unique_ptr<World> w = defaultLevel();
    ASSERT_TRUE(w);
    const std::string gltf = exportOf(*w, false);
    ASSERT_FALSE(gltf.empty());
    EXPECT_EQ(gltf[0], '{');
    EXPECT_NO_THROW((void)json::parse(gltf));
    expectRoundTrip(*w, gltf);
}

TEST(Export, TheCheckRefusesBrokenInstancing) {
    std::unique_ptr<World> w = defaultLevel();
    ASSERT_TRUE(w);
    const json good = json::parse(exportOf(*w, false));
    int node = -1;  // the instanced node with the most rocks
    for (size_t i = 0; i < good["nodes"].size(); ++i)
        if (good["nodes"][i].contains("extensions") && good["nodes"][i]["extensions"].contains("EXT_mesh_gpu_instancing") &&
            (node < 0 || good["nodes"][i]["extras"]["scree"]["count"] > good["nodes"][size_t(node)]["extras"]["scree"]["count"]))
            node = int(i);
    ASSERT_GE(node, 0);
    auto check = [&](const json& j) {
        Result<InstancingReport> r = checkLevelGltf(j.dump(), "bad.gltf");
        return r ? std::string("ok") : r.error();
    };
    EXPECT_EQ(check(good), "ok");
    {
        json j = good;
        j["nodes"][size_t(node)].erase("mesh");
        EXPECT_NE(check(j).find("instanced, but has no mesh"), std::string::npos) << check(j);
    }
    {
        json j = good;
        const int acc = j["nodes"][size_t(node)]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["_COVERAGE"];
        j["accessors"][size_t(acc)]["count"] = j["accessors"][size_t(acc)]["count"].get<int>() - 1;
        EXPECT_NE(check(j).find("_COVERAGE has"), std::string::npos) << check(j);
    }
    {
        json j = good;
        j["nodes"][size_t(node)]["extras"]["scree"]["deposit"].erase("transition");
        EXPECT_NE(check(j).find("deposit parameter transition is missing"), std::string::npos) << check(j);
    }
    {
        json j = good;
        j["nodes"][size_t(node)]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["COVERAGE"] = 0;
        EXPECT_NE(check(j).find("neither TRS nor custom"), std::string::npos) << check(j);
    }
    {
        // A rotation that is not a unit quaternion, in the binary buffer: the accessor made to read
        // the translations (three floats and the next rock's first) as quaternions.
        json j = good;
        auto& attrs = j["nodes"][size_t(node)]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"];
        const int t = attrs["TRANSLATION"], r = attrs["ROTATION"];
        j["accessors"][size_t(r)]["bufferView"] = j["accessors"][size_t(t)]["bufferView"];
        j["accessors"][size_t(r)]["count"] = j["accessors"][size_t(t)]["count"].get<int>() * 3 / 4;
        for (const char* k : {"TRANSLATION", "SCALE", "_COVERAGE", "_PRESET", "_DEPOSIT_DIRECTION", "_DEPOSIT_COLOR", "_TEXTURE_OFFSET", "_TEXTURE_ROTATION"})
            if (attrs.contains(k) && std::string(k) != "ROTATION") attrs.erase(k);
        j["nodes"][size_t(node)].erase("extras");
        EXPECT_NE(check(j).find("is not a unit quaternion"), std::string::npos) << check(j);
    }
    EXPECT_NE(checkLevelGltf("not a glTF", "x.glb").error().find("x.glb: not a glTF (neither a GLB nor JSON)"), std::string::npos);
}

TEST(Export, TheInstanceTableHasEveryRockInBothFormats) {
    std::unique_ptr<World> w = defaultLevel();
    ASSERT_TRUE(w);
    const InstanceTable& t = w->table();
    Result<std::string> csv = instanceTable(*w, "csv");
    ASSERT_TRUE(csv) << csv.error();
    std::istringstream in(*csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "id,layer,asset,px,py,pz,qx,qy,qz,qw,sx,sy,sz,preset,coverage,dx,dy,dz");
    size_t n = 0;
    while (std::getline(in, line)) {
        if (n == t.placed) {  // the first scattered rock: its address, layer, asset and coverage
            std::vector<std::string> f;
            std::stringstream s(line);
            for (std::string x; std::getline(s, x, ',');) f.push_back(x);
            ASSERT_EQ(f.size(), 18u) << line;
            EXPECT_EQ(f[0], w->addressOf(n).str());
            EXPECT_EQ(f[1], w->scene().layers[0].name);
            EXPECT_EQ(f[2], w->scene().assets[t.asset[n]].name);
            EXPECT_FLOAT_EQ(std::stof(f[3]), t.model[n][3].x);
            EXPECT_EQ(std::stof(f[14]), t.deposit[n].coverage);  // %.9g round-trips a float
        }
        ++n;
    }
    EXPECT_EQ(n, rockRows(t));
    Result<std::string> js = instanceTable(*w, "json");
    ASSERT_TRUE(js) << js.error();
    const json j = json::parse(*js);
    ASSERT_EQ(j.size(), rockRows(t));
    EXPECT_EQ(j[0]["id"], w->addressOf(0).str());
    EXPECT_EQ(j[0]["coverage"].get<float>(), t.deposit[0].coverage);
    EXPECT_FALSE(instanceTable(*w, "xml"));
}

TEST(Export, ACancelledExportStopsWithoutAResult) {
    std::unique_ptr<World> w = defaultLevel();
    ASSERT_TRUE(w);
    Progress p;
    p.cancel = true;
    ProgressScope scope(&p);
    Result<std::string> r = exportLevel(*w, {});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "cancelled");
}

TEST(Export, APresetThatDiffersWithinANodeIsAnAttributeAndNamesAreQuotedInTheTable) {
    Result<Scene> sc = loadScene(std::string(SCREE_CONTENT_DIR) + "/scenes/default.json");
    ASSERT_TRUE(sc) << sc.error();
    std::unique_ptr<World> first = defaultLevel();
    ASSERT_TRUE(first);
    const size_t row = first->table().layerBegin[2];  // the first stone: a dense layer, many rocks a node
    ASSERT_EQ(first->table().ids[row].kind, RowKind::Scattered);
    Scene s = *sc;
    s.layers[2].overrideFor(first->table().ids[row].id).deposit.preset = "moss";
    s.layers[0].name = "big \"ones\", north";
    Result<std::unique_ptr<World>> w = World::create(s);
    ASSERT_TRUE(w) << w.error();
    const long mossRow = (*w)->rowOf(first->addressOf(row));
    ASSERT_GE(mossRow, 0);
    ASSERT_EQ((*w)->table().preset[size_t(mossRow)], (*w)->presets().indexOf("moss"));
    const std::string glb = exportOf(**w);
    expectRoundTrip(**w, glb);  // the moss rock's preset included
    Result<InstancingReport> r = checkLevelGltf(glb, "moss.glb");
    ASSERT_TRUE(r) << r.error();
    EXPECT_NE(std::find(r->attributes.begin(), r->attributes.end(), "_PRESET"), r->attributes.end());
    Result<std::string> csv = instanceTable(**w, "csv");
    ASSERT_TRUE(csv) << csv.error();
    EXPECT_NE(csv->find(",\"big \"\"ones\"\", north\","), std::string::npos);
}

TEST(Export, ALevelWithNothingToInstanceIsAValidExportWithoutTheExtension) {
    Result<Scene> sc = loadScene(std::string(SCREE_CONTENT_DIR) + "/scenes/default.json");
    ASSERT_TRUE(sc) << sc.error();
    Scene s = *sc;
    s.layers.clear();
    s.instances.clear();
    s.timeline = {};
    Result<std::unique_ptr<World>> w = World::create(s);
    ASSERT_TRUE(w) << w.error();
    LevelExportStats st;
    const std::string glb = exportOf(**w, true, &st);
    EXPECT_EQ(st.instances, 0u);
    EXPECT_EQ(st.terrainChunks, 64u);
    const json j = json::parse(glb.substr(20, *reinterpret_cast<const uint32_t*>(glb.data() + 12)));
    EXPECT_EQ(j["extensionsRequired"], json::array({"KHR_mesh_quantization"}));  // no instancing asked of the client
    Result<InstancingReport> r = checkLevelGltf(glb, "bare.glb");
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(r->nodes, 0u);
}
