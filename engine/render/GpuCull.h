// Internal to render/: culling on the GPU (shaders/cull.comp, shaders/hiz.comp). The rock rows'
// bounding spheres and assets live in storage buffers (updated with the rows an edit touched); a
// compute pass per view tests every row against the frustum and, in the main pass, against a
// depth pyramid of what is already drawn (the terrain), picks its LOD by the same rules as
// selectInstances() (Culling.h), and writes the Visible list and one indirect draw command per
// asset and LOD group. The draws then take their instance counts and ranges from those
// commands (glMultiDrawElementsIndirect, gl_BaseInstance), so the CPU never walks the rows in a
// frame; it reads back one count per group (the frame's statistics, and which assets need their
// impostor baked), a few dozen bytes.
//
// The list is the CPU path's entry for entry (rows ascend within a group, whatever the threads),
// so a picture does not depend on the path, only on what the pyramid leaves out, and that is
// only what the depth test would have hidden.
//
//   cull.sync(S.instances, S.hiddenRows, hiddenChanged);
//   cull.buildPyramid(S.shaders, target);                  // after the terrain is drawn
//   Result<RockGroups> g = cull.run(S.shaders, view, assets, cull.main);
//   drawRocksIndirect(...)                                  // from cull.main.commands
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "core/Result.h"
#include "render/Culling.h"
#include "render/GlObjects.h"
#include "render/InstanceBuffer.h"
#include "render/RenderTargetImpl.h"
#include "render/ShaderLibrary.h"

namespace scree::gpu {

// What a view asks of the cull (RenderOptions for the screen, a texel for a depth map).
struct CullView {
    glm::mat4 viewProj{1.f};
    glm::vec3 eye{0.f}, forward{0.f, 0.f, -1.f};
    float nearPlane = 0.1f;
    bool screen = true;         // false: a depth map (LOD by uTexel, no hidden rows)
    bool cull = true;           // false: every row at LOD 0
    bool hidden = false;        // leave out the rows flagged hidden
    bool occlusion = false;     // test against the pyramid (buildPyramid first, same view)
    float pixelsPerRadian = 1.f, errorPixels = 1.f, minPixels = 0.f, switchPerMetre = 0.f, fadeBand = 0.f, texel = 0.f;
    int forceLod = -1;
};

// An asset's LODs as the cull and the indirect draws see them.
struct CullAsset {
    std::array<float, kMaxRockLods> relativeError{};
    int lodCount = 1;
    std::vector<GLsizei> indexCount;
    std::vector<size_t> firstIndex;
    std::vector<GLint> baseVertex;
};

// One view's output: the Visible list (bound at binding 2 by run()) and the commands, 5 uints a
// group: DrawElementsIndirectCommand for the LOD slots, DrawArraysIndirectCommand (4 vertices)
// for the impostor slot.
struct CullOutput {
    gl::Buffer visible, commands, groupInfo;
    size_t visibleCapacity = 0, groups = 0;
};

class GpuCull {
public:
    // ARB_shader_draw_parameters (gl_BaseInstance) is what the draws need beyond GL 4.5.
    static bool supported();
    // The rock rows' spheres and assets (and the hidden flags) into the cull's buffers.
    void sync(InstanceBuffer& rows, const std::vector<uint8_t>& hidden, bool hiddenChanged);  // (takes its sphere changes)
    // The depth pyramid of `target`'s depth buffer as it is now.
    Status buildPyramid(ShaderLibrary& shaders, const RenderTarget::Impl& target);
    // Culls for `view` into `out`; returns the groups' counts (and sets `occluded`).
    Result<RockGroups> run(ShaderLibrary& shaders, const CullView& view, const std::vector<CullAsset>& assets, CullOutput& out,
                           size_t* occluded = nullptr);
    CullOutput main, casters;

private:
    gl::Buffer mSpheres, mMeta, mAssetLods, mCodes, mWgCounts, mGroupMesh;
    size_t mCapacity = 0, mRows = 0, mWgCapacity = 0;
    gl::Texture mPyramid;
    int mPyramidW = 0, mPyramidH = 0, mLevels = 0, mViewW = 0, mViewH = 0;
};

}  // namespace scree::gpu
