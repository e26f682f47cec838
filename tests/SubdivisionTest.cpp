// OpenSubdiv smoothing: face counts, limit-surface normals and tangents.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

TEST(Subdivision, QuadCountsFollowCatmullClarkAtEveryLevel) {
    // Catmull-Clark splits a quad into 4 and an n-gon into n quads: a cube (6 quads) gives 6 * 4^L
    // quads, a pentagon 5 * 4^(L-1). Expected counts come from these formulas, not from the code
    // under test; OpenSubdiv's uniform refiner must agree with them too.
    PolyMesh c = cube(false);
    for (int level = 0; level <= 4; ++level) {
        const size_t quads = size_t(6) << (2 * level);
        Result<TriMesh> m = subdivide(c, {.level = level}, "cube");
        ASSERT_TRUE(m) << m.error();
        EXPECT_EQ(m->triangleCount(), quads * 2) << "level " << level;
        Result<int> uniform = uniformRefinedFaceCount(c, level, "cube");
        ASSERT_TRUE(uniform);
        EXPECT_EQ(size_t(*uniform), quads) << "level " << level;
    }
}

TEST(Subdivision, NgonCountsFollowCatmullClark) {
    Result<PolyMesh> c = parseObj("v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.6 0\nv -0.5 1 0\nf 1 2 3 4 5\n", "pent");
    ASSERT_TRUE(c);
    for (int level = 1; level <= 3; ++level) {
        const size_t quads = size_t(5) << (2 * (level - 1));
        Result<TriMesh> m = subdivide(*c, {.level = level}, "pent");
        ASSERT_TRUE(m) << m.error();
        EXPECT_EQ(m->triangleCount(), quads * 2) << "level " << level;
    }
}

TEST(Subdivision, BundledRockCountsFollowCatmullClark) {
    Result<PolyMesh> cage = readObj(std::string(SCREE_CONTENT_DIR) + "/meshes/rock.obj");
    ASSERT_TRUE(cage) << cage.error();
    ASSERT_EQ(cage->faceCount(), 384u);  // all quads (ObjImportTest): 6 sides of 8 x 8
    for (int level = 0; level <= 3; ++level) {
        Result<TriMesh> m = subdivide(*cage, {.level = level}, "rock.obj");
        ASSERT_TRUE(m) << m.error();
        EXPECT_EQ(m->triangleCount(), (size_t(384) << (2 * level)) * 2) << "level " << level;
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
    Result<TriMesh> m = subdivide(cube(true), {.level = 3}, "cube");
    ASSERT_TRUE(m) << m.error();
    for (const Vertex& v : m->vertices) {
        glm::vec3 t(v.tangent);
        EXPECT_NEAR(glm::length(t), 1.f, 1e-4f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.f, 1e-4f);
        EXPECT_TRUE(v.tangent.w == 1.f || v.tangent.w == -1.f);
    }
    // On the +Z face (first face, u along +X, v along +Y), the tangent points along +X.
    int onFace = 0;
    for (const Vertex& v : m->vertices)
        if (v.normal.z > 0.9f) {
            EXPECT_GT(v.tangent.x, 0.85f);
            EXPECT_EQ(v.tangent.w, 1.f);
            ++onFace;
        }
    EXPECT_GT(onFace, 4);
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

TEST(Subdivision, UvsStayInsideTheChartsAndSpreadOverThem) {
    // Each cube face is one chart over [0,1]²: every UV stays inside, and the charts are filled
    // (UVs from near 0 to near 1 on both axes, not collapsed to a point).
    Result<TriMesh> m = subdivide(cube(true), {.level = 3}, "cube");
    ASSERT_TRUE(m);
    ASSERT_FALSE(m->vertices.empty());
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const Vertex& v : m->vertices) {
        EXPECT_GE(v.uv.x, -1e-5f);
        EXPECT_LE(v.uv.x, 1.f + 1e-5f);
        EXPECT_GE(v.uv.y, -1e-5f);
        EXPECT_LE(v.uv.y, 1.f + 1e-5f);
        lo = glm::min(lo, v.uv);
        hi = glm::max(hi, v.uv);
    }
    EXPECT_LT(lo.x, 0.05f);
    EXPECT_LT(lo.y, 0.05f);
    EXPECT_GT(hi.x, 0.95f);
    EXPECT_GT(hi.y, 0.95f);
}

TEST(Subdivision, UvsFollowThePositionAcrossAChart) {
    // A flat 2x2 grid of quads with one chart, u = (x + 1) / 2 and v = (y + 1) / 2 at the cage:
    // on the smoothed patch u grows with x and v with y (away from the open boundary, where the
    // limit surface rounds its corners inwards while the UVs keep theirs), and they span the chart.
    Result<PolyMesh> c = parseObj(
        "v -1 -1 0\nv 0 -1 0\nv 1 -1 0\nv -1 0 0\nv 0 0 0\nv 1 0 0\nv -1 1 0\nv 0 1 0\nv 1 1 0\n"
        "vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 0.5\nvt 0.5 0.5\nvt 1 0.5\nvt 0 1\nvt 0.5 1\nvt 1 1\n"
        "f 1/1 2/2 5/5 4/4\nf 2/2 3/3 6/6 5/5\nf 4/4 5/5 8/8 7/7\nf 5/5 6/6 9/9 8/8\n",
        "grid.obj");
    ASSERT_TRUE(c) << c.error();
    Result<TriMesh> m = subdivide(*c, {.level = 3}, "grid.obj");
    ASSERT_TRUE(m) << m.error();
    ASSERT_GT(m->vertices.size(), 100u);
    glm::vec2 lo(1e9f), hi(-1e9f);
    int ordered = 0, pairs = 0;
    auto inside = [](const Vertex& v) { return std::fabs(v.position.x) < 0.6f && std::fabs(v.position.y) < 0.6f; };
    for (size_t i = 0; i < m->vertices.size(); ++i) {
        const Vertex& a = m->vertices[i];
        lo = glm::min(lo, a.uv);
        hi = glm::max(hi, a.uv);
        if (!inside(a)) continue;
        for (size_t j = i + 1; j < m->vertices.size(); ++j) {
            const Vertex& b = m->vertices[j];
            if (!inside(b)) continue;
            const glm::vec3 dp = b.position - a.position;
            const glm::vec2 du = b.uv - a.uv;
            // Vertices of one grid column sit a few mm apart in x on the limit surface: compare
            // vertices at least a sixth of a grid step (0.125) apart.
            if (std::fabs(dp.x) > 0.02f) ++pairs, ordered += (dp.x > 0) == (du.x > 0);
            if (std::fabs(dp.y) > 0.02f) ++pairs, ordered += (dp.y > 0) == (du.y > 0);
        }
    }
    ASSERT_GT(pairs, 1000);
    EXPECT_EQ(ordered, pairs);
    EXPECT_LT(glm::length(lo), 0.1f);
    EXPECT_GT(std::min(hi.x, hi.y), 0.9f);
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

TEST(Subdivision, NonManifoldCageIsSmoothedIntoAFiniteSurface) {
    // Three faces sharing one edge: OpenSubdiv handles non-manifold topology. Our contract: the
    // cage is accepted and every face gives its quads, with finite positions and unit normals.
    Result<PolyMesh> c = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", "nm.obj");
    ASSERT_TRUE(c);
    Result<TriMesh> m = subdivide(*c, {.level = 2}, "nm.obj");
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->triangleCount(), size_t(3 * 3 * 4) * 2);  // a triangle gives 3 quads, then 4 each
    ASSERT_FALSE(m->vertices.empty());
    for (const Vertex& v : m->vertices) {
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(v.position[k]) && std::isfinite(v.normal[k]));
        EXPECT_NEAR(glm::length(v.normal), 1.f, 1e-3f);
    }
}

TEST(Subdivision, NonFiniteOrHugeCageCoordinatesAreRefusedByName) {
    // A cage built in code (not read from an OBJ, whose reader already refuses these) is checked
    // by the subdivision itself: a NaN, an infinity or a coordinate past 1e6 would make the limit
    // derivatives overflow and the renderer draw NaN.
    const float bad[] = {std::nanf(""), INFINITY, -INFINITY, 3e30f, -1.5e6f};
    for (float x : bad) {
        PolyMesh c = cube(true);
        c.positions[6].y = x;
        Result<TriMesh> m = subdivide(c, {.level = 1}, "cage.obj");
        ASSERT_FALSE(m) << x;
        EXPECT_EQ(m.error(), "cage.obj: vertex 7 is not a finite position within +-1e6") << x;
        c = cube(true);
        c.uvs[2].x = x;
        m = subdivide(c, {.level = 1}, "cage.obj");
        ASSERT_FALSE(m) << x;
        EXPECT_EQ(m.error(), "cage.obj: texture coordinate 3 is not finite within +-1e6") << x;
    }
    // The limit itself is fine at 1e6.
    PolyMesh c = cube(true);
    for (glm::vec3& p : c.positions) p *= 1e6f;
    Result<TriMesh> m = subdivide(c, {.level = 2}, "big.obj");
    ASSERT_TRUE(m) << m.error();
    EXPECT_NEAR(m->boundsMax.x, 1e6f * 0.8f, 1e6f * 0.2f);  // the limit of a cube lies inside it
}

TEST(Subdivision, NearlyDegenerateUvsStillGiveAUnitTangentFrame) {
    // One face's texture chart squeezed to 1e-6 by 1e-11, on a cage at the largest allowed scale
    // (dP/du about 1e12 there, the UV determinant about 1e-17); then a chart 3e-20 wide on a unit
    // cube, where dP/du is about 5e19 and its squared length overflows a float. The tangent must
    // still be a finite unit vector in the surface plane, on every vertex.
    Result<PolyMesh> thin = parseObj(
        "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0 0\nvt 0.00000000000000000003 0\nvt 0.00000000000000000003 1\nvt 0 1\n"
        "f 5/5 6/6 7/7 8/8\nf 2/1 1/2 4/3 3/4\nf 6/1 2/2 3/3 7/4\nf 1/1 5/2 8/3 4/4\nf 8/1 7/2 3/3 4/4\nf 1/1 2/2 6/3 5/4\n",
        "thinner.obj");
    ASSERT_TRUE(thin) << thin.error();
    Result<TriMesh> tm = subdivide(*thin, {.level = 2}, "thinner.obj");
    ASSERT_TRUE(tm) << tm.error();
    int onChart = 0;
    for (const Vertex& v : tm->vertices) {
        const glm::vec3 t(v.tangent);
        ASSERT_NEAR(glm::length(t), 1.f, 1e-3f) << v.position.x << " " << v.position.y << " " << v.position.z;
        EXPECT_NEAR(glm::dot(t, v.normal), 0.f, 1e-3f);
        if (v.normal.z > 0.99f) {
            EXPECT_GT(std::fabs(t.x), 0.99f);  // u runs along x on the +Z face, however squeezed
            ++onChart;
        }
    }
    EXPECT_GT(onChart, 0);
    Result<PolyMesh> c = parseObj(
        "v -1e6 -1e6 -1e6\nv 1e6 -1e6 -1e6\nv 1e6 1e6 -1e6\nv -1e6 1e6 -1e6\nv -1e6 -1e6 1e6\nv 1e6 -1e6 1e6\nv 1e6 1e6 1e6\nv -1e6 1e6 1e6\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0 0\nvt 0.000001 0\nvt 0.000001 0.00000000001\nvt 0 0.00000000001\n"
        "f 5/5 6/6 7/7 8/8\nf 2/1 1/2 4/3 3/4\nf 6/1 2/2 3/3 7/4\nf 1/1 5/2 8/3 4/4\nf 8/1 7/2 3/3 4/4\nf 1/1 2/2 6/3 5/4\n",
        "thin.obj");
    ASSERT_TRUE(c) << c.error();
    Result<TriMesh> m = subdivide(*c, {.level = 2}, "thin.obj");
    ASSERT_TRUE(m) << m.error();
    for (const Vertex& v : m->vertices) {
        const glm::vec3 t(v.tangent);
        ASSERT_TRUE(std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z));
        EXPECT_NEAR(glm::length(t), 1.f, 1e-3f);
        EXPECT_NEAR(glm::dot(t, v.normal), 0.f, 1e-3f);
    }
}
