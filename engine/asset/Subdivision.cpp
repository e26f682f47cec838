#include "asset/Subdivision.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <memory>

namespace scree {
namespace {
using namespace OpenSubdiv;

struct P3 {
    glm::vec3 p{0.f};
    void Clear(void* = nullptr) { p = glm::vec3(0.f); }
    void AddWithWeight(const P3& s, float w) { p += w * s.p; }
};
struct P2 {
    glm::vec2 p{0.f};
    void Clear(void* = nullptr) { p = glm::vec2(0.f); }
    void AddWithWeight(const P2& s, float w) { p += w * s.p; }
};

Status validateCage(const PolyMesh& cage, const std::string& name) {
    if (cage.positions.empty() || cage.faceSizes.empty()) return makeError(name + ": mesh has no faces");
    size_t total = 0;
    for (int n : cage.faceSizes) {
        if (n < 3) return makeError(name + ": face with fewer than 3 vertices");
        total += static_cast<size_t>(n);
    }
    if (total != cage.faceIndices.size()) return makeError(name + ": face index count mismatch");
    // A face that uses a vertex twice has no Catmull-Clark topology (importMesh triangulates it).
    size_t off = 0;
    for (size_t f = 0; f < cage.faceSizes.size(); ++f) {
        const size_t n = size_t(cage.faceSizes[f]);
        std::vector<int> c(cage.faceIndices.begin() + long(off), cage.faceIndices.begin() + long(off + n));
        std::sort(c.begin(), c.end());
        if (std::adjacent_find(c.begin(), c.end()) != c.end())
            return makeError(name + ": face " + std::to_string(f + 1) + " uses the same vertex twice");
        off += n;
    }
    auto inRange = [](float x) { return std::isfinite(x) && std::fabs(x) <= kMaxCageCoordinate; };
    for (size_t i = 0; i < cage.positions.size(); ++i) {
        const glm::vec3& p = cage.positions[i];
        if (!inRange(p.x) || !inRange(p.y) || !inRange(p.z))
            return makeError(name + ": vertex " + std::to_string(i + 1) + " is not a finite position within +-1e6");
    }
    for (size_t i = 0; i < cage.uvs.size(); ++i) {
        const glm::vec2& t = cage.uvs[i];
        if (!inRange(t.x) || !inRange(t.y))
            return makeError(name + ": texture coordinate " + std::to_string(i + 1) + " is not finite within +-1e6");
    }
    for (int i : cage.faceIndices)
        if (i < 0 || static_cast<size_t>(i) >= cage.positions.size()) return makeError(name + ": vertex index out of range");
    if (cage.hasUvs()) {
        if (cage.faceUvIndices.size() != total) return makeError(name + ": uv index count mismatch");
        for (int i : cage.faceUvIndices)
            if (i < 0 || static_cast<size_t>(i) >= cage.uvs.size()) return makeError(name + ": uv index out of range");
    }
    return okStatus();
}

std::unique_ptr<Far::TopologyRefiner> makeRefiner(const PolyMesh& cage, Far::TopologyDescriptor::FVarChannel& channel) {
    Far::TopologyDescriptor desc;
    desc.numVertices = static_cast<int>(cage.positions.size());
    desc.numFaces = static_cast<int>(cage.faceSizes.size());
    desc.numVertsPerFace = cage.faceSizes.data();
    desc.vertIndicesPerFace = cage.faceIndices.data();
    if (cage.hasUvs()) {
        channel.numValues = static_cast<int>(cage.uvs.size());
        channel.valueIndices = cage.faceUvIndices.data();
        desc.numFVarChannels = 1;
        desc.fvarChannels = &channel;
    }
    Sdc::Options sdc;
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    // UV chart borders stay straight where the cage puts them, so the texture atlas lines up.
    sdc.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_BOUNDARIES);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options opts(Sdc::SCHEME_CATMARK, sdc);
    opts.validateFullTopology = true;
    return std::unique_ptr<Far::TopologyRefiner>(Factory::Create(desc, opts));
}

}  // namespace

Result<int> uniformRefinedFaceCount(const PolyMesh& cage, int level, const std::string& name) {
    if (level < 0 || level > kMaxSubdivisionLevel)
        return makeError(name + ": subdivision level " + std::to_string(level) + " is outside [0, " + std::to_string(kMaxSubdivisionLevel) + "]");
    if (Status s = validateCage(cage, name); !s) return s.takeError();
    Far::TopologyDescriptor::FVarChannel channel;
    auto refiner = makeRefiner(cage, channel);
    if (!refiner) return makeError(name + ": topology cannot be subdivided (non-manifold or degenerate faces)");
    refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));
    return refiner->GetLevel(level).GetNumFaces();
}

Result<TriMesh> subdivide(const PolyMesh& cage, const SubdivisionDesc& d, const std::string& name) {
    const int level = d.level;
    if (level < 0 || level > kMaxSubdivisionLevel)
        return makeError(name + ": subdivision level " + std::to_string(level) + " is outside [0, " + std::to_string(kMaxSubdivisionLevel) + "]");
    if (Status s = validateCage(cage, name); !s) return s.takeError();

    // Output size check before any work: quads = 4^L per quad face, n * 4^(L-1) per n-gon.
    size_t quads = 0;
    for (int n : cage.faceSizes) {
        size_t per = n == 4 ? (size_t(1) << (2 * level)) : size_t(n) * (level > 0 ? (size_t(1) << (2 * (level - 1))) : 1);
        quads += per;
    }
    if (quads > kMaxSubdividedQuads)
        return makeError(name + ": subdivision level " + std::to_string(level) + " would make " + std::to_string(quads) +
                         " quads, over the limit of " + std::to_string(kMaxSubdividedQuads));

    Far::TopologyDescriptor::FVarChannel channel;
    auto refiner = makeRefiner(cage, channel);
    if (!refiner) return makeError(name + ": topology cannot be subdivided (non-manifold or degenerate faces)");
    const bool hasUv = cage.hasUvs();

    Far::PatchTableFactory::Options patchOpts(4);
    patchOpts.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    patchOpts.useInfSharpPatch = true;
    int fvarChannel = 0;
    if (hasUv) {
        patchOpts.generateFVarTables = true;
        patchOpts.generateFVarLegacyLinearPatches = false;
        patchOpts.numFVarChannels = 1;
        patchOpts.fvarChannelIndices = &fvarChannel;
    }
    refiner->RefineAdaptive(patchOpts.GetRefineAdaptiveOptions());
    std::unique_ptr<Far::PatchTable> patches(Far::PatchTableFactory::Create(*refiner, patchOpts));
    if (!patches) return makeError(name + ": cannot build limit patches");

    // Vertex primvars through all refined levels, then the end-cap local points.
    const int nRefined = refiner->GetNumVerticesTotal();
    std::vector<P3> verts(static_cast<size_t>(nRefined + patches->GetNumLocalPoints()));
    for (size_t i = 0; i < cage.positions.size(); ++i) verts[i].p = cage.positions[i];
    Far::PrimvarRefiner primvar(*refiner);
    {
        P3* src = verts.data();
        for (int l = 1; l < refiner->GetNumLevels(); ++l) {
            P3* dst = src + refiner->GetLevel(l - 1).GetNumVertices();
            primvar.Interpolate(l, src, dst);
            src = dst;
        }
        if (patches->GetNumLocalPoints() > 0) patches->ComputeLocalPointValues(verts.data(), verts.data() + nRefined);
    }
    std::vector<P2> uvs;
    if (hasUv) {
        const int nFv = refiner->GetNumFVarValuesTotal(0);
        uvs.resize(static_cast<size_t>(nFv + patches->GetNumLocalPointsFaceVarying(0)));
        for (size_t i = 0; i < cage.uvs.size(); ++i) uvs[i].p = cage.uvs[i];
        P2* src = uvs.data();
        for (int l = 1; l < refiner->GetNumLevels(); ++l) {
            P2* dst = src + refiner->GetLevel(l - 1).GetNumFVarValues(0);
            primvar.InterpolateFaceVarying(l, src, dst, 0);
            src = dst;
        }
        if (patches->GetNumLocalPointsFaceVarying(0) > 0)
            patches->ComputeLocalPointValuesFaceVarying(uvs.data(), uvs.data() + nFv, 0);
    }

    Far::PatchMap patchMap(*patches);
    Far::PtexIndices ptex(*refiner);
    TriMesh out;
    out.vertices.reserve(quads * 2 + 1024);
    out.indices.reserve(quads * 6);

    auto evaluate = [&](int ptexFace, float s, float t, Vertex& v) -> bool {
        const Far::PatchTable::PatchHandle* h = patchMap.FindPatch(ptexFace, s, t);
        if (!h) return false;
        float wP[20], wDs[20], wDt[20];
        patches->EvaluateBasis(*h, s, t, wP, wDs, wDt);
        Far::ConstIndexArray cvs = patches->GetPatchVertices(*h);
        glm::vec3 P(0.f), Ds(0.f), Dt(0.f);
        for (int k = 0; k < cvs.size(); ++k) {
            const glm::vec3& c = verts[static_cast<size_t>(cvs[k])].p;
            P += wP[k] * c;
            Ds += wDs[k] * c;
            Dt += wDt[k] * c;
        }
        v.position = P;  // kept even when the derivative is degenerate (the caller nudges for the frame)
        // Normalise the derivatives first so the cross product cannot overflow on large meshes.
        float ls = glm::length(Ds), lt = glm::length(Dt);
        if (!(ls > 1e-20f) || !(lt > 1e-20f) || !std::isfinite(ls) || !std::isfinite(lt)) return false;
        glm::vec3 n = glm::cross(Ds / ls, Dt / lt);
        float len = glm::length(n);
        if (!(len > 1e-6f)) return false;  // degenerate derivative: caller nudges inward
        n /= len;
        v.normal = n;
        glm::vec3 dPdU = Ds, dPdV = Dt;
        v.uv = glm::vec2(s, t);
        if (hasUv) {
            float fP[20], fDs[20], fDt[20];
            patches->EvaluateBasisFaceVarying(*h, s, t, fP, fDs, fDt, 0);
            Far::ConstIndexArray fcv = patches->GetPatchFVarValues(*h, 0);
            glm::vec2 uv(0.f), uvS(0.f), uvT(0.f);
            for (int k = 0; k < fcv.size(); ++k) {
                const glm::vec2& c = uvs[static_cast<size_t>(fcv[k])].p;
                uv += fP[k] * c;
                uvS += fDs[k] * c;
                uvT += fDt[k] * c;
            }
            v.uv = uv;
            float det = uvS.x * uvT.y - uvT.x * uvS.y;
            if (std::fabs(det) > 1e-20f) {
                dPdU = (Ds * uvT.y - Dt * uvS.y) / det;
                dPdV = (Dt * uvS.x - Ds * uvT.x) / det;
            }
        }
        // dP/du is huge where the UV chart is squeezed (a chart 3e-20 wide: 5e19 on a unit cage,
        // whose squared length overflows): scaled to its largest component, it keeps its direction.
        const float big = std::max(std::fabs(dPdU.x), std::max(std::fabs(dPdU.y), std::fabs(dPdU.z)));
        if (big > 1e15f) dPdU /= big;  // inf gives 0 or NaN: the fallback below
        glm::vec3 T = dPdU - n * glm::dot(n, dPdU);
        float tl = glm::length(T);
        if (!(tl > 1e-12f)) {
            T = glm::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            T = glm::normalize(T - n * glm::dot(n, T));
        } else {
            T /= tl;
        }
        float w = glm::dot(glm::cross(n, T), dPdV) < 0.f ? -1.f : 1.f;
        v.tangent = glm::vec4(T, w);
        return true;
    };

    const Far::TopologyLevel& base = refiner->GetLevel(0);
    for (int f = 0; f < base.GetNumFaces(); ++f) {
        const int n = base.GetFaceVertices(f).size();
        const int firstPtex = ptex.GetFaceId(f);
        const int subFaces = n == 4 ? 1 : n;
        const int N = n == 4 ? (1 << level) : (level > 0 ? (1 << (level - 1)) : 1);
        for (int sf = 0; sf < subFaces; ++sf) {
            const int face = firstPtex + sf;
            const uint32_t first = static_cast<uint32_t>(out.vertices.size());
            for (int j = 0; j <= N; ++j) {
                for (int i = 0; i <= N; ++i) {
                    float s = float(i) / float(N), t = float(j) / float(N);
                    Vertex v{};
                    if (!evaluate(face, s, t, v)) {
                        // Nudge towards the face centre for the normal and tangent only: the
                        // position stays at (s, t) so neighbouring ptex faces meet without cracks.
                        const glm::vec3 p = v.position;
                        const float e = 1e-3f;
                        if (!evaluate(face, s + (s < 0.5f ? e : -e), t + (t < 0.5f ? e : -e), v))
                            return makeError(name + ": cannot evaluate the limit surface (degenerate cage?)");
                        v.position = p;
                    }
                    out.vertices.push_back(v);
                }
            }
            const uint32_t row = static_cast<uint32_t>(N + 1);
            for (int j = 0; j < N; ++j)
                for (int i = 0; i < N; ++i) {
                    uint32_t a = first + uint32_t(j) * row + uint32_t(i), b = a + 1, c = a + row + 1, e = a + row;
                    out.indices.insert(out.indices.end(), {a, b, c, a, c, e});
                }
        }
    }
    // The guarantee the renderer relies on (a NaN would blank a whole instance, or its shadow):
    // checked here once rather than trusted to every corner of the patch evaluation above.
    for (size_t i = 0; i < out.vertices.size(); ++i) {
        const Vertex& v = out.vertices[i];
        const float* f = &v.position.x;
        static_assert(sizeof(Vertex) == 12 * sizeof(float), "position, normal, tangent, uv: 12 floats");
        bool finite = true;
        for (int k = 0; k < 12; ++k) finite = finite && std::isfinite(f[k]);
        if (!finite || std::fabs(glm::length(v.normal) - 1.f) > 1e-3f || std::fabs(glm::length(glm::vec3(v.tangent)) - 1.f) > 1e-3f)
            return makeError(name + ": the limit surface has no finite position or frame at vertex " + std::to_string(i + 1) +
                             " of " + std::to_string(out.vertices.size()) + " (degenerate cage?)");
    }
    out.computeBounds();
    return out;
}

}  // namespace scree
