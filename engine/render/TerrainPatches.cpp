#include "render/TerrainPatches.h"

#include <algorithm>
#include <cmath>

namespace scree::gpu {

namespace {
// A terrain patch: (Q+1)² grid vertices then a skirt copy of the border, as (i, j, skirt).
PatchMesh makePatch(int q) {
    std::vector<glm::vec3> v;
    std::vector<uint32_t> idx;
    for (int j = 0; j <= q; ++j)
        for (int i = 0; i <= q; ++i) v.push_back({float(i), float(j), 0.f});
    auto id = [&](int i, int j) { return uint32_t(j * (q + 1) + i); };
    for (int j = 0; j < q; ++j)
        for (int i = 0; i < q; ++i) {
            uint32_t a = id(i, j), b = id(i + 1, j), c = id(i, j + 1), e = id(i + 1, j + 1);
            idx.insert(idx.end(), {a, c, b, b, c, e});
        }
    // Skirts along the four borders, both windings (seen from either side of the seam).
    auto border = [&](auto at) {
        for (int k = 0; k < q; ++k) {
            glm::ivec2 p0 = at(k), p1 = at(k + 1);
            uint32_t t0 = id(p0.x, p0.y), t1 = id(p1.x, p1.y);
            uint32_t s0 = uint32_t(v.size()), s1 = s0 + 1;
            v.push_back({float(p0.x), float(p0.y), 1.f});
            v.push_back({float(p1.x), float(p1.y), 1.f});
            idx.insert(idx.end(), {t0, s0, t1, t1, s0, s1, t0, t1, s0, t1, s1, s0});
        }
    };
    border([&](int k) { return glm::ivec2(k, 0); });
    border([&](int k) { return glm::ivec2(k, q); });
    border([&](int k) { return glm::ivec2(0, k); });
    border([&](int k) { return glm::ivec2(q, k); });
    PatchMesh m;
    m.vao = gl::createVertexArray();
    m.vbo = gl::createBuffer();
    m.ibo = gl::createBuffer();
    glNamedBufferStorage(m.vbo.id(), GLsizeiptr(v.size() * sizeof(glm::vec3)), v.data(), 0);
    glNamedBufferStorage(m.ibo.id(), GLsizeiptr(idx.size() * sizeof(uint32_t)), idx.data(), 0);
    glVertexArrayVertexBuffer(m.vao.id(), 0, m.vbo.id(), 0, sizeof(glm::vec3));
    glVertexArrayElementBuffer(m.vao.id(), m.ibo.id());
    glEnableVertexArrayAttrib(m.vao.id(), 0);
    glVertexArrayAttribFormat(m.vao.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(m.vao.id(), 0, 0);
    m.indexCount = GLsizei(idx.size());
    return m;
}
// A chunk's error at each LOD: the largest vertical distance between a post and the LOD's
// triangles (the patch's split: a-c-b, b-c-e, the diagonal from (i+1, j) to (i, j+1)) over it.
// Cells that the terrain's last post clamps (a resolution that is not 64k + 1) are measured
// against the nearest LOD post instead.
void measureErrors(const Heightfield& T, TerrainChunk& c, int i1, int j1) {
    const int res = T.resolution();
    for (int l = 1; l < kTerrainLodCount; ++l) {
        const int s = 1 << l;
        float worst = c.error[l - 1];
        for (int j = c.firstPost.y; j <= j1; ++j)
            for (int i = c.firstPost.x; i <= i1; ++i) {
                const int ci = (i - c.firstPost.x) / s, cj = (j - c.firstPost.y) / s;
                const int ia = c.firstPost.x + ci * s, ja = c.firstPost.y + cj * s;
                const int ib = ia + s, jc = ja + s;
                float h;
                if (ib > res - 1 || jc > res - 1) {
                    h = T.post(std::min(ia + ((i - ia) * 2 >= s ? s : 0), res - 1), std::min(ja + ((j - ja) * 2 >= s ? s : 0), res - 1));
                } else {
                    const float u = float(i - ia) / float(s), v = float(j - ja) / float(s);
                    const float ha = T.post(ia, ja), hb = T.post(ib, ja), hc = T.post(ia, jc), he = T.post(ib, jc);
                    h = u + v <= 1.f ? ha + u * (hb - ha) + v * (hc - ha) : he + (1.f - u) * (hc - he) + (1.f - v) * (hb - he);
                }
                worst = std::max(worst, std::fabs(h - T.post(i, j)));
            }
        c.error[l] = worst;
    }
}
}  // namespace

void TerrainPatches::upload(const Heightfield& T, float textureTiling) {
    mHas = true;
    mRes = T.resolution();
    mSize = T.size();
    mSpacing = T.spacing();
    mTiling = textureTiling;
    std::vector<float> h(size_t(mRes) * size_t(mRes));
    float lo = 1e30f, hi = -1e30f;
    for (int j = 0; j < mRes; ++j)
        for (int i = 0; i < mRes; ++i) {
            float v = T.post(i, j);
            h[size_t(j) * size_t(mRes) + size_t(i)] = v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    mRange = {lo, hi};
    mHeights = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(mHeights.id(), 1, GL_R32F, mRes, mRes);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(mHeights.id(), 0, 0, 0, mRes, mRes, GL_RED, GL_FLOAT, h.data());
    glTextureParameteri(mHeights.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(mHeights.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    if (!mPatches[0].vao)
        for (int l = 0; l < kTerrainLodCount; ++l) mPatches[l] = makePatch(kTerrainChunkQuads >> l);
    mChunks.clear();
    const int n = std::max(1, (mRes - 2) / kTerrainChunkQuads + 1);
    mSide = n;
    const float skirt = 2.f * mSpacing * float(1 << (kTerrainLodCount - 1));
    for (int cj = 0; cj < n; ++cj)
        for (int ci = 0; ci < n; ++ci) {
            TerrainChunk c;
            c.firstPost = {ci * kTerrainChunkQuads, cj * kTerrainChunkQuads};
            c.cell = {ci, cj};
            int i1 = std::min(c.firstPost.x + kTerrainChunkQuads, mRes - 1);
            int j1 = std::min(c.firstPost.y + kTerrainChunkQuads, mRes - 1);
            float cl = 1e30f, ch = -1e30f;
            for (int j = c.firstPost.y; j <= j1; ++j)
                for (int i = c.firstPost.x; i <= i1; ++i) {
                    cl = std::min(cl, T.post(i, j));
                    ch = std::max(ch, T.post(i, j));
                }
            measureErrors(T, c, i1, j1);
            float x0 = -0.5f * mSize;
            c.lo = {x0 + float(c.firstPost.x) * mSpacing, cl - skirt, x0 + float(c.firstPost.y) * mSpacing};
            c.hi = {x0 + float(i1) * mSpacing, ch, x0 + float(j1) * mSpacing};
            mChunks.push_back(c);
        }
}

void TerrainPatches::bind() const {
    if (mHas) glBindTextureUnit(10, mHeights.id());
}

int TerrainPatches::draw(GLuint p, int terrainRow, const size_t counts[kTerrainLodCount], size_t base) const {
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "uTerrainInstance"), terrainRow);
    glUniform1i(glGetUniformLocation(p, "uResolution"), mRes);
    glUniform4f(glGetUniformLocation(p, "uTerrain"), -0.5f * mSize, mSpacing, 0.f, mTiling);
    const GLint baseLoc = glGetUniformLocation(p, "uChunkBase");
    size_t first = base;
    int draws = 0;
    for (int l = 0; l < kTerrainLodCount; ++l) {
        if (counts[l] == 0) continue;
        glUniform1i(baseLoc, GLint(first));
        glBindVertexArray(mPatches[l].vao.id());
        glDrawElementsInstanced(GL_TRIANGLES, mPatches[l].indexCount, GL_UNSIGNED_INT, nullptr, GLsizei(counts[l]));
        first += counts[l];
        ++draws;
    }
    return draws;
}

}  // namespace scree::gpu
