// OpenSubdiv smoothing: face counts, limit-surface normals and tangents.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "asset/ObjImport.h"
#include "asset/Subdivision.h"

using namespace scree;

namespace {
// A unit cube centred at the origin, counter-clockwise faces seen from outside, one UV chart per
// face.
PolyMesh cube(bool uvs) {
    const char* text =
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "f 5/1 6/2 7/3 8/4\nf 2/1 1/2 4/3 3/4\nf 6/1 2/2 3/3 7/4\nf 1/1 5/2 8/3 4/4\nf 8/1 7/2 3/3 4/4\nf 1/1 2/2 6/3 5/4\n";
    const char* noUv =
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
        "f 5 6 7 8\nf 2 1 4 3\nf 6 2 3 7\nf 1 5 8 4\nf 8 7 3 4\nf 1 2 6 5\n";
    Result<PolyMesh> m = parseObj(uvs ? text : noUv, "cube.obj");
    EXPECT_TRUE(m) << (m ? "" : m.error());
    return *m;
}
}  // namespace

TEST(Subdivision, CubeLevel2Gives96Quads) {
    PolyMesh c = cube(true);
    Result<int> uniform = uniformRefinedFaceCount(c, 2, "cube");
    ASSERT_TRUE(uniform) << uniform.error();
    EXPECT_EQ(*uniform, 96);
    Result<TriMesh> m = subdivide(c, {.level = 2}, "cube");
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->triangleCount(), 96u * 2u);
}

TEST(Subdivision, CountsMatchUniformRefinementAtEveryLevel) {
    PolyMesh c = cube(false);
    for (int level = 0; level <= 4; ++level) {
        Result<int> uniform = uniformRefinedFaceCount(c, level, "cube");
        Result<TriMesh> m = subdivide(c, {.level = level}, "cube");
        ASSERT_TRUE(uniform && m);
        EXPECT_EQ(m->triangleCount(), size_t(*uniform) * 2) << "level " << level;
    }
}

TEST(Subdivision, NgonCountsMatchUniformRefinement) {
    Result<PolyMesh> c = parseObj("v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.6 0\nv -0.5 1 0\nf 1 2 3 4 5\n", "pent");
    ASSERT_TRUE(c);
    for (int level = 1; level <= 3; ++level) {
        Result<int> uniform = uniformRefinedFaceCount(*c, level, "pent");
        Result<TriMesh> m = subdivide(*c, {.level = level}, "pent");
        ASSERT_TRUE(uniform && m) << (m ? "" : m.error());
        EXPECT_EQ(m->triangleCount(), size_t(*uniform) * 2);
    }
}

TEST(Subdivision, LimitNormalsAreUnitAndPointOutwards) {
    Result<TriMesh> m = subdivide(cube(true), {.level = 3}, "cube");
    ASSERT_TRUE(m) << m.error();
    for (const Vertex& v : m->vertices) {
        EXPECT_NEAR(glm::length(v.normal), 1.f, 1e-4f);
        // The smoothed cube is convex and centred: the outward normal points away from the centre.
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.5f);
        // The limit surface of a cube lies inside the cage.
        EXPECT_LT(glm::length(v.position), std::sqrt(3.f));
    }
}

TEST(Subdivision, TangentsFollowTheUvsAndAreOrthogonalToNormals) {
    Result<TriMesh> m = subdivide(cube(true), {.level = 2}, "cube");
    ASSERT_TRUE(m) << m.error();
    for (const Vertex& v : m->vertices) {
        glm::vec3 t(v.tangent);
        EXPECT_NEAR(glm::length(t), 1.f, 1e-4f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.f, 1e-4f);
        EXPECT_TRUE(v.tangent.w == 1.f || v.tangent.w == -1.f);
    }
    // On the +Z face (first face, u along +X, v along +Y), the tangent points along +X.
    for (const Vertex& v : m->vertices)
        if (v.normal.z > 0.99f) {
            EXPECT_GT(v.tangent.x, 0.9f);
            EXPECT_EQ(v.tangent.w, 1.f);
        }
}

TEST(Subdivision, TangentFollowsRotatedUvs) {
    // The +Z face's UVs turned a quarter: u now grows towards -Y (u = 1 at y = -1, 0 at y = +1)
    // and v towards +X, so dP/du (the tangent) must point along -Y there, not along the ptex
    // direction +X, and the frame stays right-handed (w = +1).
    Result<PolyMesh> c = parseObj(
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "f 5/2 6/3 7/4 8/1\nf 2/1 1/2 4/3 3/4\nf 6/1 2/2 3/3 7/4\nf 1/1 5/2 8/3 4/4\nf 8/1 7/2 3/3 4/4\nf 1/1 2/2 6/3 5/4\n",
        "rot.obj");
    ASSERT_TRUE(c) << c.error();
    Result<TriMesh> m = subdivide(*c, {.level = 2}, "rot.obj");
    ASSERT_TRUE(m) << m.error();
    int checked = 0;
    for (const Vertex& v : m->vertices)
        if (v.normal.z > 0.99f) {
            EXPECT_LT(v.tangent.y, -0.9f) << v.tangent.x << " " << v.tangent.y << " " << v.tangent.z;
            EXPECT_EQ(v.tangent.w, 1.f);
            ++checked;
        }
    EXPECT_GT(checked, 0);
}

TEST(Subdivision, PlanarNgonNormalsFaceTheWinding) {
    Result<PolyMesh> c = parseObj("v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.6 0\nv -0.5 1 0\nf 1 2 3 4 5\n", "pent");
    ASSERT_TRUE(c);
    Result<TriMesh> m = subdivide(*c, {.level = 2}, "pent");
    ASSERT_TRUE(m) << m.error();
    for (const Vertex& v : m->vertices) EXPECT_GT(v.normal.z, 0.99f);  // counter-clockwise seen from +Z
}

TEST(Subdivision, UvsStayInsideTheCharts) {
    Result<TriMesh> m = subdivide(cube(true), {.level = 2}, "cube");
    ASSERT_TRUE(m);
    for (const Vertex& v : m->vertices) {
        EXPECT_GE(v.uv.x, -1e-5f);
        EXPECT_LE(v.uv.x, 1.f + 1e-5f);
        EXPECT_GE(v.uv.y, -1e-5f);
        EXPECT_LE(v.uv.y, 1.f + 1e-5f);
    }
}

TEST(Subdivision, LevelOutOfRangeIsRefused) {
    Result<TriMesh> m = subdivide(cube(false), {.level = 20}, "cube.obj");
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().find("cube.obj: subdivision level 20 is outside [0, 6]"), std::string::npos) << m.error();
}

TEST(Subdivision, InconsistentCageIsRefused) {
    PolyMesh c = cube(false);
    c.faceIndices[3] = 99;  // points past the vertex list
    Result<TriMesh> m = subdivide(c, {.level = 1}, "bad.obj");
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error(), "bad.obj: vertex index out of range");
}

TEST(Subdivision, NonManifoldCageStillGivesAFiniteSurface) {
    // Three faces sharing one edge: OpenSubdiv handles non-manifold topology; we must not crash
    // or produce NaNs.
    Result<PolyMesh> c = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", "nm.obj");
    ASSERT_TRUE(c);
    Result<TriMesh> m = subdivide(*c, {.level = 2}, "nm.obj");
    if (!m) return;  // refusing is acceptable too
    for (const Vertex& v : m->vertices) {
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(v.position[k]) && std::isfinite(v.normal[k]));
    }
}
