// Internal to render/: the world's instance table on the GPU (columns, render/GpuLayout.h).
// sync() packs only the rows and columns the world says changed, a slice of rows at a time, and
// uploads them as sub-ranges; the buffer is recreated only when the rows outgrow its capacity.
#pragma once
#include <algorithm>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "render/GlObjects.h"
#include "render/GpuLayout.h"
#include "render/InstanceLayout.h"
#include "world/World.h"

namespace scree::gpu {

// The columns of a row that `fields` (rowfield bits) touch, packed into the CPU mirror.
void packInstanceColumns(const InstanceColumns& in, std::vector<glm::vec4>& cpu, size_t capacity, size_t row, uint64_t fields);
// The same for a set of buffer columns: bit c for column c (InstanceLayout::columnsOf gives them
// for row fields once, for every row of a range; bits 0 and 1, the transform, go together).
uint32_t columnsOf(uint64_t fields);
void packColumns(const InstanceColumns& in, std::vector<glm::vec4>& cpu, size_t capacity, size_t row, uint32_t columns);

class InstanceBuffer {
public:
    struct SyncResult {
        size_t rowsPacked = 0;
        size_t bytesUploaded = 0;
        bool recreated = false;
        bool castersChanged = false;      // a row moved, appeared or disappeared
        bool directionsChanged = false;   // the set of shelter directions (or their maps) changed
    };
    // Brings the GPU copy up to `world`'s table; `changes` says what changed since the last call
    // (everything on the first).
    SyncResult sync(const World& world, const WorldChanges& changes);

    GLuint buffer() const { return mBuffer.id(); }
    size_t capacity() const { return mCapacity; }
    size_t rockCount() const { return mRocks; }        // rows before the terrain's
    int terrainRow() const { return mTerrainRow; }     // -1 without a terrain
    const std::vector<glm::vec4>& spheres() const { return mSpheres; }  // per rock row: centre, radius
    const std::vector<uint16_t>& assets() const { return mAssets; }     // per rock row: the scene asset it draws
    const std::vector<glm::vec3>& shelterDirections() const { return mShelterDirections; }
    unsigned mappingsInUse() const { return mMappings; }  // rocks: bit 0 UV, bit 1 triplanar
    int terrainMapping() const { return mTerrainMapping; }
    bool shelterInUse() const { return mShelterInUse; }
    // The rock rows whose sphere or asset changed since the last call ([begin, end); empty when
    // begin >= end), for the GPU cull's copy.
    void takeSphereChanges(size_t& begin, size_t& end) {
        begin = mSphereBegin, end = std::min(mSphereEnd, mRocks);
        mSphereBegin = SIZE_MAX, mSphereEnd = 0;
    }

private:
    // Packs `row` into row `stageRow` of a stage whose columns are `stageRows` long.
    void packRow(const World& w, size_t row, uint32_t columns, std::vector<glm::vec4>& stage, size_t stageRows, size_t stageRow);
    void assignShelterMaps(const World& w, std::vector<int>& index, bool& changed);
    // Uploads the columns `columns` of rows [begin, end) from a stage that holds just those rows.
    void upload(size_t begin, size_t end, uint32_t columns, const std::vector<glm::vec4>& stage, SyncResult& r);

    gl::Buffer mBuffer;
    size_t mCapacity = 0, mRows = 0, mRocks = 0;
    int mTerrainRow = -1;
    std::vector<glm::vec4> mSpheres;
    std::vector<uint16_t> mAssets;
    size_t mSphereBegin = SIZE_MAX, mSphereEnd = 0;
    std::vector<glm::vec3> mShelterDirections;
    std::vector<int> mShelterIndex;  // per row
    unsigned mMappings = 0;
    int mTerrainMapping = 0;
    bool mShelterInUse = false;
};

}  // namespace scree::gpu
