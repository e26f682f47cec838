// Bringing a mesh in: polygons OpenSubdiv cannot take triangulated exactly, texture coordinates
// generated for the faces without them (the others keep theirs), OBJ objects and groups, and
// glTF read through tinygltf with node transforms, welded seams and every reference checked.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "asset/GltfImport.h"
#include "asset/MeshImport.h"
#include "asset/ObjImport.h"
#include "asset/Polygon.h"
#include "asset/Subdivision.h"
#include "asset/UvAtlas.h"

using namespace scree;

namespace {
double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) { return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y); }

bool insidePolygon(const std::vector<glm::vec3>& p, glm::dvec2 x) {  // even-odd, in the XY plane
    bool in = false;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        if ((p[i].y > x.y) != (p[j].y > x.y) && x.x < (p[j].x - p[i].x) * (x.y - p[i].y) / (p[j].y - p[i].y) + p[i].x) in = !in;
    }
    return in;
}

// Every sample point inside the polygon lies in exactly one triangle, every one outside in none,
// and the triangles' areas add up to the polygon's.
void expectExactCover(const std::vector<glm::vec3>& poly, const std::vector<std::array<int, 3>>& tris) {
    ASSERT_EQ(tris.size(), poly.size() - 2);
    double area = 0.0, sum = 0.0;
    for (size_t i = 0; i < poly.size(); ++i) area += 0.5 * (double(poly[i].x) * poly[(i + 1) % poly.size()].y - double(poly[(i + 1) % poly.size()].x) * poly[i].y);
    glm::dvec2 lo(1e9), hi(-1e9);
    for (const glm::vec3& v : poly) {
        lo = glm::min(lo, glm::dvec2(v));
        hi = glm::max(hi, glm::dvec2(v));
    }
    for (const auto& t : tris) {
        double a = 0.5 * cross2(glm::dvec2(poly[size_t(t[0])]), glm::dvec2(poly[size_t(t[1])]), glm::dvec2(poly[size_t(t[2])]));
        EXPECT_GE(a, 0.0) << "a triangle is clockwise";
        sum += a;
    }
    EXPECT_NEAR(sum, area, 1e-9 * std::max(1.0, area));
    const int n = 97;  // an odd grid so no sample falls on the test shapes' grid-aligned edges
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            glm::dvec2 s = lo + (hi - lo) * glm::dvec2((x + 0.37) / n, (y + 0.61) / n);  // off the diagonals too
            int hits = 0;
            for (const auto& t : tris) {
                glm::dvec2 a(poly[size_t(t[0])]), b(poly[size_t(t[1])]), c(poly[size_t(t[2])]);
                if (cross2(a, b, s) > 0 && cross2(b, c, s) > 0 && cross2(c, a, s) > 0) ++hits;
            }
            EXPECT_EQ(hits, insidePolygon(poly, s) ? 1 : 0) << "sample " << s.x << "," << s.y;
        }
}

std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
        for (int k = 3; k >= 0; --k) out += t[(v >> (6 * k)) & 63];
    }
    if (i + 1 == in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16;
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8;
        out += t[(v >> 18) & 63];
        out += t[(v >> 12) & 63];
        out += t[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

// A glTF with one mesh: a unit square in the XY plane (two triangles, UVs), placed by `node`.
struct GltfSquare {
    nlohmann::json doc;
    std::string bin;
    GltfSquare(const nlohmann::json& node, bool withUv = true) {
        const float pos[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        const float uv[] = {0, 1, 1, 1, 1, 0, 0, 0};
        const uint16_t idx[] = {0, 1, 2, 0, 2, 3};
        bin.append(reinterpret_cast<const char*>(pos), sizeof pos);
        bin.append(reinterpret_cast<const char*>(uv), sizeof uv);
        bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
        nlohmann::json attrs = {{"POSITION", 0}};
        if (withUv) attrs["TEXCOORD_0"] = 1;
        doc = {{"asset", {{"version", "2.0"}, {"generator", "scree test"}}},
               {"scenes", {{{"nodes", {0}}}}},
               {"scene", 0},
               {"nodes", {node}},
               {"meshes", {{{"name", "square"}, {"primitives", {{{"attributes", attrs}, {"indices", 2}, {"mode", 4}}}}}}},
               {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
               {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
                                {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 32}},
                                {{"buffer", 0}, {"byteOffset", 80}, {"byteLength", 12}}}},
               {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
                               {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                              {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
                              {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}}};
        doc["nodes"][0]["mesh"] = 0;
    }
    std::string text() const { return doc.dump(); }
    std::string glb() const {  // the same document, binary: JSON chunk + BIN chunk
        nlohmann::json d = doc;
        d["buffers"][0].erase("uri");
        std::string json = d.dump();
        while (json.size() % 4) json += ' ';
        std::string b = bin;
        while (b.size() % 4) b += '\0';
        auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
        std::string out = "glTF" + u32(2) + u32(uint32_t(12 + 8 + json.size() + 8 + b.size()));
        out += u32(uint32_t(json.size())) + u32(0x4E4F534Au) + json;
        out += u32(uint32_t(b.size())) + u32(0x004E4942u) + b;
        return out;
    }
};

glm::vec3 faceNormal(const PolyMesh& m, size_t f) {
    std::vector<glm::vec3> p;
    size_t off = 0;
    for (size_t i = 0; i < f; ++i) off += size_t(m.faceSizes[i]);
    for (int k = 0; k < m.faceSizes[f]; ++k) p.push_back(m.positions[size_t(m.faceIndices[off + size_t(k)])]);
    return glm::normalize(newellNormal(p));
}
}  // namespace

// [Polygons]
TEST(Polygon, ConcavePolygonsAreCoveredExactly) {
    // An L, a comb (many reflex corners) and a star.
    std::vector<glm::vec3> L{{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
    std::vector<glm::vec3> comb{{0, 0, 0}, {7, 0, 0}, {7, 3, 0}, {6, 3, 0}, {6, 1, 0}, {5, 1, 0}, {5, 3, 0}, {4, 3, 0},
                                {4, 1, 0}, {3, 1, 0}, {3, 3, 0}, {2, 3, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
    std::vector<glm::vec3> star;
    for (int i = 0; i < 18; ++i) {
        float a = 6.2831853f * float(i) / 18.f, r = i % 2 ? 0.4f : 1.f;
        star.emplace_back(r * std::cos(a), r * std::sin(a), 0.f);
    }
    for (const auto* p : {&L, &comb, &star}) {
        EXPECT_FALSE(isConvexPolygon(*p));
        bool self = true;
        auto tris = triangulatePolygon(*p, &self);
        EXPECT_FALSE(self);
        expectExactCover(*p, tris);
    }
}

TEST(Polygon, ConvexNgonsAreKeptUpToTheLimit) {
    std::vector<glm::vec3> hex, big;
    for (int i = 0; i < 6; ++i) hex.emplace_back(std::cos(1.0471976f * float(i)), std::sin(1.0471976f * float(i)), 0.f);
    for (int i = 0; i < 40; ++i) big.emplace_back(std::cos(0.15707963f * float(i)), std::sin(0.15707963f * float(i)), 0.f);
    EXPECT_TRUE(keepAsNgon(hex));
    EXPECT_TRUE(isConvexPolygon(big));
    EXPECT_FALSE(keepAsNgon(big));  // convex, but past kMaxKeptNgonVertices
    expectExactCover(big, triangulatePolygon(big));
}

TEST(Polygon, ABowTieStillGivesNMinusTwoTriangles) {
    std::vector<glm::vec3> bow{{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}};
    bool self = false;
    auto tris = triangulatePolygon(bow, &self);
    EXPECT_EQ(tris.size(), 2u);
    for (const auto& t : tris)
        for (int k : t) EXPECT_LT(size_t(k), bow.size());
}

// [OBJ]
TEST(MeshImport, ObjConcaveAndLargeFacesAreTriangulatedAndSubdivide) {
    std::string t = "v 0 0 0\nv 3 0 0\nv 3 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\n";
    for (int i = 0; i < 200; ++i) t += "v " + std::to_string(10 + std::cos(0.031415926 * i)) + " " + std::to_string(std::sin(0.031415926 * i)) + " 0\n";
    t += "f 1 2 3 4 5 6\nf";
    for (int i = 7; i <= 206; ++i) t += " " + std::to_string(i);
    t += "\n";
    ImportReport rep;
    Result<PolyMesh> m = parseObj(t, "t.obj", {}, &rep);
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->faceSizes, (std::vector<int>{6, 200}));  // as in the file
    ASSERT_TRUE(prepareCage(*m, {}, rep, "t.obj"));
    EXPECT_EQ(m->faceSizes.size(), 4u + 198u);
    for (int n : m->faceSizes) EXPECT_EQ(n, 3);
    bool noted = false;
    for (const std::string& n : rep.notes) noted = noted || n.find("2 concave or large polygons triangulated") != std::string::npos;
    EXPECT_TRUE(noted);
    Result<TriMesh> s = subdivide(*m, {.level = 1}, "t.obj");
    ASSERT_TRUE(s) << s.error();
}

TEST(MeshImport, FacesWithoutUvsGetGeneratedOnesAndTheOthersKeepTheirs) {
    // A cube: the top face unwrapped by hand into the lower-left quarter; the other five without.
    const char* text =
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
        "vt 0 0\nvt 0.5 0\nvt 0.5 0.5\nvt 0 0.5\n"
        "f 4/1 8/2 7/3 3/4\n"
        "f 1 2 6 5\nf 2 3 7 6\nf 5 6 7 8\nf 1 5 8 4\nf 1 4 3 2\n";
    ImportReport rep;
    Result<PolyMesh> m = parseObj(text, "c.obj", {}, &rep);
    ASSERT_TRUE(m) << m.error();
    ASSERT_TRUE(prepareCage(*m, {}, rep, "c.obj"));
    ASSERT_EQ(m->faceUvIndices.size(), m->faceIndices.size());
    const glm::vec2 kept[] = {{0, 0}, {0.5f, 0}, {0.5f, 0.5f}, {0, 0.5f}};
    for (int k = 0; k < 4; ++k) EXPECT_EQ(m->uvs[size_t(m->faceUvIndices[size_t(k)])], kept[k]);
    // The generated ones: inside [0,1]^2, off the hand-made quarter, with positive area per face
    // and no two faces overlapping (rasterised).
    const int g = 128;
    std::vector<int> owner(g * g, -1);
    for (size_t f = 0; f < 6; ++f) {
        glm::vec2 p[4];
        for (int k = 0; k < 4; ++k) p[k] = m->uvs[size_t(m->faceUvIndices[4 * f + size_t(k)])];
        double area = 0;
        for (int k = 0; k < 4; ++k) area += 0.5 * (double(p[k].x) * p[(k + 1) % 4].y - double(p[(k + 1) % 4].x) * p[k].y);
        EXPECT_GT(area, 0.01) << "face " << f << " is degenerate or mirrored in UV";
        for (int y = 0; y < g; ++y)
            for (int x = 0; x < g; ++x) {
                glm::dvec2 s((x + 0.5) / g, (y + 0.5) / g);
                bool in = cross2(p[0], p[1], s) > 0 && cross2(p[1], p[2], s) > 0 && cross2(p[2], p[3], s) > 0 && cross2(p[3], p[0], s) > 0;
                if (!in) continue;
                EXPECT_EQ(owner[size_t(y * g + x)], -1) << "faces " << owner[size_t(y * g + x)] << " and " << f << " overlap in UV";
                owner[size_t(y * g + x)] = int(f);
            }
        if (f > 0)
            for (const glm::vec2& q : p) {
                EXPECT_GE(q.x, 0.f);
                EXPECT_LE(q.x, 1.f);
                EXPECT_GE(q.y, 0.f);
                EXPECT_LE(q.y, 1.f);
            }
    }
    ASSERT_TRUE(subdivide(*m, {.level = 2}, "c.obj"));
}

TEST(MeshImport, AMeshWithNoUvsGetsAFullLayout) {
    Result<PolyMesh> m = parseObj("v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                                  "f 4 8 7 3\nf 1 2 6 5\nf 2 3 7 6\nf 5 6 7 8\nf 1 5 8 4\nf 1 4 3 2\n", "c.obj");
    ASSERT_TRUE(m);
    EXPECT_FALSE(m->hasUvs());
    ImportReport rep;
    ASSERT_TRUE(prepareCage(*m, {}, rep, "c.obj"));
    ASSERT_TRUE(m->hasUvs());
    UvFillReport again = fillMissingUvs(*m);
    EXPECT_EQ(again.faces, 0u);  // nothing left to fill
    ASSERT_FALSE(rep.notes.empty());
    EXPECT_NE(rep.notes.back().find("6 charts"), std::string::npos) << rep.notes.back();
}

TEST(MeshImport, ObjObjectsAndGroupsAreMergedOrPickedByName) {
    const char* text =
        "mtllib rock.mtl\no Big\nusemtl stone\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n"
        "o Small\nv 5 0 0 0.5 0.5 0.5\nv 6 0 0\nv 6 1 0\nv 5 1 0\nf 4 5 6 7\n";
    ImportReport rep;
    Result<PolyMesh> all = parseObj(text, "g.obj", {}, &rep);
    ASSERT_TRUE(all) << all.error();
    EXPECT_EQ(all->faceSizes, (std::vector<int>{3, 4}));
    EXPECT_EQ(rep.objects, (std::vector<std::string>{"Big", "Small"}));
    bool mtl = false, colour = false;
    for (const std::string& n : rep.notes) {
        mtl = mtl || n.find("materials ignored") != std::string::npos;
        colour = colour || n.find("vertex colours ignored") != std::string::npos;
    }
    EXPECT_TRUE(mtl);
    EXPECT_TRUE(colour);

    Result<PolyMesh> small = importMesh("unused.obj", {}, nullptr);  // a path that does not exist
    EXPECT_FALSE(small);
    Result<PolyMesh> one = parseObj(text, "g.obj", {.object = "Small"});
    ASSERT_TRUE(one) << one.error();
    EXPECT_EQ(one->faceSizes, (std::vector<int>{4}));
    ImportReport r2;
    ASSERT_TRUE(prepareCage(*one, {.object = "Small"}, r2, "g.obj"));
    EXPECT_EQ(one->positions.size(), 4u);  // the other object's vertices dropped
    EXPECT_EQ(one->positions[0], glm::vec3(5, 0, 0));

    Result<PolyMesh> none = parseObj(text, "g.obj", {.object = "Pebble"});
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error(), "g.obj: no object or group named 'Pebble' (it has: Big, Small)");
}

TEST(MeshImport, UnknownExtensionIsRefusedWithTheFormats) {
    Result<PolyMesh> m = importMesh("rock.fbx");
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error(), "rock.fbx: not a mesh Scree reads (.obj, .gltf or .glb)");
}

// [glTF]
TEST(GltfImport, ANodeTransformLandsTheMeshWhereItSays) {
    // Translate (10, 0, -2), rotate 90 degrees about +Y, scale 2: the square's corner (1, 0, 0)
    // goes to scale (2,0,0) -> rotate (0,0,-2) -> translate (10, 0, -4).
    nlohmann::json node = {{"name", "placed"}, {"translation", {10, 0, -2}}, {"rotation", {0, 0.70710678, 0, 0.70710678}}, {"scale", {2, 2, 2}}};
    GltfSquare sq(node);
    for (const std::string& bytes : {sq.text(), sq.glb()}) {
        ImportReport rep;
        Result<PolyMesh> m = parseGltf(bytes, "sq.gltf", "", {}, &rep);
        ASSERT_TRUE(m) << m.error();
        ASSERT_EQ(m->positions.size(), 4u);
        auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
        EXPECT_TRUE(near(m->positions[0], {10, 0, -2}));
        EXPECT_TRUE(near(m->positions[1], {10, 0, -4})) << m->positions[1].x << " " << m->positions[1].y << " " << m->positions[1].z;
        EXPECT_TRUE(near(m->positions[2], {10, 2, -4}));
        // The front face turned with the node: +Z rotated 90 degrees about Y is +X.
        EXPECT_GT(faceNormal(*m, 0).x, 0.99f);
        // glTF's v runs down: (0, 1) in the file is Scree's (0, 0).
        EXPECT_EQ(m->uvs[size_t(m->faceUvIndices[0])], glm::vec2(0, 0));
        EXPECT_EQ(rep.objects, (std::vector<std::string>{"square", "placed"}));
    }
    // A matrix node, and a mirroring one: the winding flips back so the face still points outward
    // of the mirrored shape (-Z here).
    GltfSquare mat(nlohmann::json{{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 5, 1}}});
    Result<PolyMesh> mm = parseGltf(mat.text(), "m.gltf", "");
    ASSERT_TRUE(mm) << mm.error();
    EXPECT_EQ(mm->positions[0], glm::vec3(0, 0, 5));
    EXPECT_LT(faceNormal(*mm, 0).z, -0.99f);
}

TEST(GltfImport, SeamsAreWeldedAndMeshesPickedByName) {
    GltfSquare sq(nlohmann::json::object());
    // Two more nodes with the same mesh: three squares, merged; or one node by name.
    sq.doc["nodes"] = {{{"mesh", 0}, {"name", "a"}}, {{"mesh", 0}, {"name", "b"}, {"translation", {3, 0, 0}}}};
    sq.doc["scenes"][0]["nodes"] = {0, 1};
    Result<PolyMesh> both = parseGltf(sq.text(), "s.gltf", "");
    ASSERT_TRUE(both) << both.error();
    EXPECT_EQ(both->faceSizes.size(), 4u);
    EXPECT_EQ(both->positions.size(), 8u);  // 4 per square: the triangles share their diagonal's vertices
    Result<PolyMesh> b = parseGltf(sq.text(), "s.gltf", "", {.object = "b"});
    ASSERT_TRUE(b) << b.error();
    EXPECT_EQ(b->positions[0], glm::vec3(3, 0, 0));
    Result<PolyMesh> none = parseGltf(sq.text(), "s.gltf", "", {.object = "c"});
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error(), "s.gltf: no mesh or node named 'c' (it has: square, a, b)");
}

TEST(GltfImport, ExternalBuffersInsideTheFolderLoad) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / ("scree_gltf_" + std::to_string(::getpid()));
    fs::create_directories(dir / "bin");
    GltfSquare sq(nlohmann::json::object());
    sq.doc["buffers"][0]["uri"] = "bin/square%20data.bin";
    std::ofstream(dir / "bin" / "square data.bin", std::ios::binary) << sq.bin;
    std::ofstream(dir / "sq.gltf") << sq.text();
    ImportReport rep;
    Result<PolyMesh> m = importMesh((dir / "sq.gltf").string(), {}, &rep);
    EXPECT_TRUE(m) << m.error();
    fs::remove_all(dir);
}

struct BadGltf {
    const char* name;
    std::function<void(GltfSquare&)> spoil;
    const char* expect;
};
class GltfBadInput : public ::testing::TestWithParam<BadGltf> {};

TEST_P(GltfBadInput, IsRefusedWithOneLine) {
    GltfSquare sq(nlohmann::json::object());
    GetParam().spoil(sq);
    Result<PolyMesh> m = parseGltf(sq.text(), "bad.gltf", std::filesystem::temp_directory_path().string());
    ASSERT_FALSE(m) << GetParam().name;
    EXPECT_EQ(m.error().rfind("bad.gltf", 0), 0u) << m.error();
    EXPECT_NE(m.error().find(GetParam().expect), std::string::npos) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
}

INSTANTIATE_TEST_SUITE_P(
    All, GltfBadInput,
    ::testing::Values(
        BadGltf{"parent_folder", [](GltfSquare& s) { s.doc["buffers"][0]["uri"] = "../secret.bin"; }, "leaves the file's folder"},
        BadGltf{"encoded_parent", [](GltfSquare& s) { s.doc["buffers"][0]["uri"] = "%2e%2e/secret.bin"; }, "leaves the file's folder"},
        BadGltf{"absolute", [](GltfSquare& s) { s.doc["buffers"][0]["uri"] = "/etc/passwd"; }, "absolute path"},
        BadGltf{"network", [](GltfSquare& s) { s.doc["buffers"][0]["uri"] = "https://example.com/rock.bin"; }, "network"},
        BadGltf{"image_network", [](GltfSquare& s) { s.doc["images"] = {{{"uri", "http://x/y.png"}}}; }, "images[0].uri"},
        BadGltf{"count_past_view", [](GltfSquare& s) { s.doc["accessors"][0]["count"] = 5; }, "run past the end of its buffer view"},
        BadGltf{"huge_count", [](GltfSquare& s) { s.doc["accessors"][0]["count"] = 4000000000u; }, "bad.gltf"},
        BadGltf{"view_past_buffer", [](GltfSquare& s) { s.doc["bufferViews"][0]["byteLength"] = 400; }, "bad.gltf"},
        BadGltf{"index_past_vertices", [](GltfSquare& s) {
                    uint16_t nine = 9;
                    std::memcpy(&s.bin[80], &nine, 2);
                    s.doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(s.bin);
                }, "index 9 is past its 4 vertices"},
        BadGltf{"no_position", [](GltfSquare& s) { s.doc["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); }, "no POSITION"},
        BadGltf{"int_positions", [](GltfSquare& s) { s.doc["accessors"][0]["componentType"] = 5125; }, "component type"},
        BadGltf{"draco", [](GltfSquare& s) { s.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"}; s.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"}; }, "KHR_draco_mesh_compression"},
        BadGltf{"node_cycle", [](GltfSquare& s) { s.doc["nodes"][0]["children"] = {0}; }, "bad.gltf"},
        BadGltf{"not_json", [](GltfSquare& s) { s.doc = "not an object"; }, "not a glTF file"}),
    [](const ::testing::TestParamInfo<BadGltf>& i) { return std::string(i.param.name); });

TEST(GltfImport, TruncatedGlbIsRefused) {
    GltfSquare sq(nlohmann::json::object());
    std::string glb = sq.glb();
    for (size_t cut : {size_t(3), size_t(12), size_t(30), glb.size() - 4}) {
        Result<PolyMesh> m = parseGltf(glb.substr(0, cut), "t.glb", "");
        ASSERT_FALSE(m) << cut;
        EXPECT_EQ(m.error().find('\n'), std::string::npos);
    }
}

TEST(MeshImport, ClosingCornersAndBridgedHolesAsRealExportersWriteThem) {
    // "f 1 2 3 4 1": the closing corner repeated (3D Exploration writes this); then a square with
    // a square hole, the hole bridged in through vertices 5 and 9 (LightWave writes this).
    const char* text =
        "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nv 1 1 0\nv 1 3 0\nv 3 3 0\nv 3 1 0\n"
        "f 1 2 3 4 1\n"
        "f 1 2 3 4 1 5 6 7 8 5\n";
    ImportReport rep;
    Result<PolyMesh> m = parseObj(text, "k.obj", {}, &rep);
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->faceSizes, (std::vector<int>{4, 10}));  // the first lost its closing corner
    ASSERT_TRUE(prepareCage(*m, {}, rep, "k.obj"));
    // The quad is kept; the keyhole became triangles covering the square minus the hole: 16 - 4.
    double area = 0.0;
    size_t off = 4, tris = 0;
    for (size_t f = 1; f < m->faceSizes.size(); ++f, off += 3) {
        ASSERT_EQ(m->faceSizes[f], 3);
        glm::vec3 a = m->positions[size_t(m->faceIndices[off])], b = m->positions[size_t(m->faceIndices[off + 1])],
                  c = m->positions[size_t(m->faceIndices[off + 2])];
        area += 0.5 * double(glm::cross(b - a, c - a).z);
        ++tris;
    }
    EXPECT_NEAR(area, 12.0, 1e-5);
    EXPECT_GE(tris, 8u);
    bool bridged = false;
    for (const std::string& n : rep.notes) bridged = bridged || n.find("meet themselves") != std::string::npos;
    EXPECT_TRUE(bridged);
}

TEST(GltfImport, TrailingCornersAreDroppedWithANoteAndQuantizedPositionsRead) {
    GltfSquare sq(nlohmann::json::object());
    sq.doc["accessors"][2]["count"] = 5;  // 5 corners: one triangle and two left over
    ImportReport rep;
    Result<PolyMesh> m = parseGltf(sq.text(), "t.gltf", "", {}, &rep);
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->faceSizes.size(), 1u);
    ASSERT_FALSE(rep.notes.empty());
    EXPECT_NE(rep.notes.front().find("not a multiple of 3"), std::string::npos);

    // KHR_mesh_quantization: positions as normalised shorts, scaled back by the node (x4).
    GltfSquare q(nlohmann::json{{"scale", {4, 4, 4}}});
    const int16_t pos[] = {0, 0, 0, 32767, 0, 0, 32767, 32767, 0, 0, 32767, 0};
    std::memcpy(q.bin.data(), pos, sizeof pos);  // the first 24 of the 48 position bytes
    q.doc["bufferViews"][0]["byteStride"] = 8;   // 6 bytes per element, padded to 8
    std::string packed(48, '\0');
    for (int v = 0; v < 4; ++v) std::memcpy(&packed[size_t(8 * v)], &pos[3 * v], 6);
    std::memcpy(q.bin.data(), packed.data(), 48);
    q.doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(q.bin);
    q.doc["accessors"][0]["componentType"] = 5122;
    q.doc["accessors"][0]["normalized"] = true;
    q.doc["accessors"][0]["max"] = {32767, 32767, 0};
    q.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    q.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    Result<PolyMesh> qm = parseGltf(q.text(), "q.gltf", "");
    ASSERT_TRUE(qm) << qm.error();
    EXPECT_NEAR(qm->positions[2].x, 4.f, 1e-4f);
    EXPECT_NEAR(qm->positions[2].y, 4.f, 1e-4f);
    // Without the extension, integer positions are refused.
    q.doc.erase("extensionsUsed");
    q.doc.erase("extensionsRequired");
    EXPECT_FALSE(parseGltf(q.text(), "q.gltf", ""));
}

TEST(MeshImport, FilesFromAssimpsSampleSetThatWereMisnamedNowSayWhatTheyAre) {
    // glTF 1.0 (assimp-testmodels' models/glTF/): named as such, not "no triangles".
    Result<PolyMesh> v1 = parseGltf(R"({"asset": {"version": "1.0"}, "meshes": {"box": {}}})", "old.gltf", "", {}, nullptr);
    ASSERT_FALSE(v1);
    EXPECT_EQ(v1.error(), "old.gltf: glTF 1.0 (only glTF 2.0 is read: convert it, e.g. with gltf-pipeline)");
    Result<PolyMesh> v1b = parseGltf(R"({"meshes": {"box": {}}, "scene": "defaultScene"})", "older.gltf", "", {}, nullptr);
    ASSERT_FALSE(v1b);
    EXPECT_NE(v1b.error().find("glTF 1.0"), std::string::npos) << v1b.error();
    // Meshes and no node that places them (TestNoRootNode): every mesh at the origin, with a note.
    GltfSquare sq(nlohmann::json::object());
    sq.doc.erase("scenes");
    sq.doc.erase("scene");
    sq.doc["nodes"] = nlohmann::json::array();
    ImportReport rep;
    Result<PolyMesh> lib = parseGltf(sq.text(), "library.gltf", "", {}, &rep);
    ASSERT_TRUE(lib) << lib.error();
    EXPECT_EQ(lib->faceCount(), 2u);
    EXPECT_NE(std::find(rep.notes.begin(), rep.notes.end(), "no node places a mesh: every mesh read at the origin"), rep.notes.end());
    // Only points and lines: said so.
    GltfSquare lines(nlohmann::json::object());
    lines.doc["meshes"][0]["primitives"][0]["mode"] = 1;
    Result<PolyMesh> l = parseGltf(lines.text(), "lines.gltf", "", {}, nullptr);
    ASSERT_FALSE(l);
    EXPECT_EQ(l.error(), "lines.gltf: no triangles (its primitives are points or lines)");
    // A UTF-16 OBJ (box_UTF16BE.obj): one line naming the encoding.
    const std::string utf16 = std::string("\xFE\xFF\0v\0 \0" "1", 9);
    Result<PolyMesh> u = parseObj(utf16, "box_UTF16BE.obj");
    ASSERT_FALSE(u);
    EXPECT_EQ(u.error(), "box_UTF16BE.obj: UTF-16 text (save the OBJ as UTF-8 or ASCII)");
}
