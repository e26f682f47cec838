// OBJ import: good files of every polygon kind, and broken files refused with a clear message.
#include <gtest/gtest.h>

#include "asset/ObjImport.h"

using namespace scree;

TEST(ObjImport, TrianglesQuadsAndNgonsKeepTheirSizes) {
    const char* text =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 3 0.5 0\n"
        "f 1 2 3\nf 1 2 3 4\nf 2 5 7 6 3\n";
    Result<PolyMesh> m = parseObj(text, "t.obj");
    ASSERT_TRUE(m) << m.error();
    ASSERT_EQ(m->faceSizes, (std::vector<int>{3, 4, 5}));
    EXPECT_EQ(m->positions.size(), 7u);
    EXPECT_FALSE(m->hasUvs());
    EXPECT_EQ(m->faceIndices[6], 3);  // the quad's 1-based "4" -> 3
}

TEST(ObjImport, UvsAndNormalsAndNegativeIndices) {
    const char* text =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
        "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n";
    Result<PolyMesh> m = parseObj(text, "t.obj");
    ASSERT_TRUE(m) << m.error();
    ASSERT_TRUE(m->hasUvs());
    EXPECT_EQ(m->faceUvIndices, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(m->faceIndices, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(m->normals.size(), 1u);
}

TEST(ObjImport, UvsWithoutNormals) {
    Result<PolyMesh> m = parseObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3\n", "t.obj");
    ASSERT_TRUE(m) << m.error();
    EXPECT_TRUE(m->hasUvs());
}

TEST(ObjImport, BundledRockCageIsAllQuadsWithUvs) {
    Result<PolyMesh> m = readObj(std::string(SCREE_CONTENT_DIR) + "/meshes/rock.obj");
    ASSERT_TRUE(m) << m.error();
    EXPECT_TRUE(m->hasUvs());
    for (int n : m->faceSizes) EXPECT_EQ(n, 4);
}

struct BadObj {
    const char* name;
    std::string text;
    const char* expect;
};
class ObjBadInput : public ::testing::TestWithParam<BadObj> {};

TEST_P(ObjBadInput, IsRefusedWithOneLine) {
    const BadObj& c = GetParam();
    Result<PolyMesh> m = parseObj(c.text, "bad.obj");
    ASSERT_FALSE(m) << c.name;
    EXPECT_EQ(m.error().rfind("bad.obj", 0), 0u) << m.error();
    EXPECT_NE(m.error().find(c.expect), std::string::npos) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
}

INSTANTIATE_TEST_SUITE_P(
    All, ObjBadInput,
    ::testing::Values(
        BadObj{"empty", "", "empty"},
        BadObj{"only_comments", "# nothing\n\n", "no vertices"},
        BadObj{"no_faces", "v 0 0 0\nv 1 0 0\n", "no faces"},
        BadObj{"index_out_of_range", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n", "bad.obj:4: vertex index '9' is out of range"},
        BadObj{"index_zero", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 0 1 2\n", "out of range"},
        BadObj{"huge_index", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 99999999999999999999\n", "out of range"},
        BadObj{"huge_number", "v 1e400 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "not a finite number"},
        BadObj{"nan", "v nan 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n", "not a finite number"},
        BadObj{"garbage_number", "v 1.0abc 0 0\n", "not a finite number"},
        BadObj{"two_vertex_face", "v 0 0 0\nv 1 0 0\nf 1 2\n", "fewer than 3"},
        BadObj{"repeated_vertex", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 2\n", "no faces (every face is degenerate)"},
        BadObj{"binary", std::string("v 0 0 0\n\x7f" "ELF\0\0\x01", 14), "binary data"},
        BadObj{"long_line", "v 0 0 0 " + std::string(100000, '1') + "\n", "longer than"},
        BadObj{"vertex_weight", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nvw 0 1e10 1\n", "unsupported statement 'vw'"},
        BadObj{"lone_cr", "v 0 0 0\nv 1 0 0\nv 0 1 0\n# c\rf 1 2 99999999999999999999\n", "stray control character"},
        BadObj{"form_feed", "v\f1 0 0\n", "stray control character"},
        BadObj{"empty_component", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/ 2/ 3/1\n", "nothing after '/'"},
        BadObj{"face_4097", [] {
                   std::string t;
                   for (int i = 0; i < 4097; ++i) t += "v " + std::to_string(i) + " 0 0\n";
                   t += "f";
                   for (int i = 1; i <= 4097; ++i) t += " " + std::to_string(i);
                   return t + "\n";
               }(), "more than 4096 vertices"},
        BadObj{"nurbs", "v 0 0 0\ncstype bspline\n", "unsupported statement 'cstype'"}),
    [](const ::testing::TestParamInfo<BadObj>& i) { return std::string(i.param.name); });

TEST(ObjImport, CommentsSmoothingGroupsAndCrlfAreFine) {
    Result<PolyMesh> m = parseObj("# rock\r\no r\r\ns 1\r\nv 0 0 0 # origin\r\nv 1 0 0\r\nv 0 1 0\r\ns off\r\nf 1 2 3\r\n", "t.obj");
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->faceSizes.size(), 1u);
}

TEST(ObjImport, MissingFile) {
    Result<PolyMesh> m = readObj("/nonexistent/rock.obj");
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error(), "/nonexistent/rock.obj: file not found");
}
