#include "render/InstanceBuffer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace scree::gpu {

uint32_t columnsOf(uint64_t fields) { return instanceLayout().columnsOf(fields); }

void packColumns(const InstanceColumns& in, std::vector<glm::vec4>& cpu, size_t capacity, size_t row, uint32_t columns) {
    if (columns & 1u) packTransform(in.model, cpu[columnBase(0, capacity) + row], cpu[columnBase(1, capacity) + row]);
    const InstanceLayout& L = instanceLayout();
    for (uint32_t c = columns & ~((1u << kTransformColumns) - 1); c; c &= c - 1) {
        const int k = __builtin_ctz(c);
        L.packColumn(k, in, cpu[columnBase(k, capacity) + row]);
    }
}

void packInstanceColumns(const InstanceColumns& in, std::vector<glm::vec4>& cpu, size_t capacity, size_t row, uint64_t fields) {
    packColumns(in, cpu, capacity, row, columnsOf(fields));
}

void InstanceBuffer::packRow(const World& w, size_t row, uint32_t columns, std::vector<glm::vec4>& stage, size_t stageRows, size_t stageRow) {
    const InstanceTable& t = w.table();
    const std::vector<PresetImages>& maps = w.presetMaps();
    const size_t preset = size_t(std::clamp(int(t.preset[row]), 0, int(maps.size()) - 1));
    packColumns({t.model[row], t.deposit[row], int(preset), w.presets().presets()[preset].mapping, maps[preset].packedColor, mShelterIndex[row]},
                stage, stageRows, stageRow, columns);
    if ((columns & 1u) && row < mRocks) {
        const glm::mat4& m = t.model[row];
        const float s = std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
        mAssets[row] = row < t.asset.size() && t.asset[row] < w.assetCount() ? t.asset[row] : 0;
        mSpheres[row] = glm::vec4(glm::vec3(m[3]), w.rock(mAssets[row]).radius * s);
        mSphereBegin = std::min(mSphereBegin, row);
        mSphereEnd = std::max(mSphereEnd, row + 1);
    }
}

// Shelter maps: one per distinct direction (within about 1 degree), at most kMaxShelterMaps, in
// the order rows first use them; the directions after that use the closest map. A row without
// shelter has none (-1).
void InstanceBuffer::assignShelterMaps(const World& w, std::vector<int>& index, bool& changed) {
    const InstanceTable& t = w.table();
    std::vector<glm::vec3> dirs;
    index.assign(t.size(), -1);
    for (size_t row = 0; row < t.size(); ++row) {
        if (t.deposit[row].shelter <= 0.f) continue;
        const glm::vec3& d = t.shelterDirection[row];
        int best = -1;
        float bestDot = -2.f;
        for (size_t k = 0; k < dirs.size(); ++k) {
            float x = glm::dot(dirs[k], d);
            if (x > bestDot) bestDot = x, best = int(k);
        }
        if (bestDot > 0.99985f) {
            index[row] = best;
        } else if (int(dirs.size()) < kMaxShelterMaps) {
            dirs.push_back(d);
            index[row] = int(dirs.size()) - 1;
        } else {
            index[row] = best;
        }
    }
    changed = dirs != mShelterDirections;
    mShelterDirections = std::move(dirs);
}

void InstanceBuffer::upload(size_t begin, size_t end, uint32_t columns, const std::vector<glm::vec4>& stage, SyncResult& r) {
    if (begin >= end) return;
    const size_t n = end - begin;  // the stage's rows: its columns are n rows long
    for (uint32_t c = columns; c; c &= c - 1) {
        const int k = __builtin_ctz(c);
        glNamedBufferSubData(mBuffer.id(), GLintptr((columnBase(k, mCapacity) + begin) * sizeof(glm::vec4)), GLsizeiptr(n * sizeof(glm::vec4)),
                             &stage[columnBase(k, n)]);
        r.bytesUploaded += n * sizeof(glm::vec4);
    }
}

InstanceBuffer::SyncResult InstanceBuffer::sync(const World& w, const WorldChanges& changes) {
    SyncResult r;
    const InstanceTable& t = w.table();
    bool full = changes.everything || !mBuffer;
    if (!mBuffer || t.size() > mCapacity) {
        // The first buffer fits the table with a sixteenth to spare (a brush stroke's rocks); one
        // that has to grow grows by half, so a level that keeps growing is re-created seldom.
        mCapacity = mBuffer ? std::max<size_t>(t.size(), 256) * 3 / 2 : std::max<size_t>(t.size() + t.size() / 16, 256);
        mBuffer = gl::createBuffer();
        glNamedBufferData(mBuffer.id(), GLsizeiptr(mCapacity * size_t(vec4PerRow()) * sizeof(glm::vec4)), nullptr, GL_DYNAMIC_DRAW);
        r.recreated = full = true;
    }
    mRows = t.size();
    mRocks = t.hasTerrain ? t.size() - 1 : t.size();
    mTerrainRow = t.hasTerrain ? int(t.terrainRow()) : -1;
    mSpheres.resize(mRocks);
    mAssets.resize(mRocks);

    // The rows to pack, and their fields.
    std::vector<WorldChanges::Rows> dirty;
    if (full) {
        dirty.push_back({0, mRows, rowfield::kAll});
    } else {
        if (changes.rowsMoved) dirty.push_back({std::min(changes.movedFrom, mRows), mRows, rowfield::kAll});
        for (const WorldChanges::Rows& d : changes.rows) dirty.push_back({std::min(d.begin, mRows), std::min(d.end, mRows), d.fields});
        if (changes.presetMaps) dirty.push_back({0, mRows, rowfield::kPreset});
        if (changes.rock) dirty.push_back({0, mRocks, rowfield::kTransform});
    }
    uint64_t any = 0;
    for (const auto& d : dirty) {
        any |= d.fields;
        r.castersChanged |= (d.fields & rowfield::kTransform) && d.begin < std::min(d.end, mRocks);
    }
    r.castersChanged |= full || changes.rowsMoved || changes.rock;

    // Shelter maps follow the directions: re-assigned when a direction or shelter amount changed.
    if (any & (rowfield::kShelter | rowfield::kPreset)) {
        std::vector<int> index;
        bool changedSet = false;
        const std::vector<int> old = mShelterIndex;
        assignShelterMaps(w, index, changedSet);
        mShelterIndex = std::move(index);
        r.directionsChanged = changedSet || full;
        if (!full && old.size() == mShelterIndex.size()) {
            // Rows whose map changed (a direction appeared or went) need their shelter column again.
            size_t b = SIZE_MAX, e = 0;
            for (size_t row = 0; row < mRows; ++row)
                if (old[row] != mShelterIndex[row]) b = std::min(b, row), e = row + 1;
            if (b < e) dirty.push_back({b, e, rowfield::kShelter});
        } else if (!full) {
            dirty.push_back({0, mRows, rowfield::kShelter});
        }
    } else if (mShelterIndex.size() != mRows) {
        bool changedSet = false;
        assignShelterMaps(w, mShelterIndex, changedSet);
        r.directionsChanged = true;
    }
    // Packed and uploaded a slice of rows at a time through a small stage (no CPU copy of the
    // whole buffer: at 10^6 rows that copy was 290 MB).
    constexpr size_t kSlice = 8192;
    std::vector<glm::vec4> stage;
    for (const auto& d : dirty) {
        const uint32_t columns = columnsOf(d.fields);
        for (size_t b = d.begin; b < d.end; b += kSlice) {
            const size_t e = std::min(d.end, b + kSlice);
            stage.resize((e - b) * size_t(vec4PerRow()));
            for (size_t row = b; row < e; ++row) packRow(w, row, columns, stage, e - b, row - b);
            upload(b, e, columns, stage, r);
        }
        r.rowsPacked += d.end - d.begin;
    }
    if (full || (any & (rowfield::kPreset | rowfield::kShelter))) {
        mMappings = 0;
        mShelterInUse = false;
        for (size_t row = 0; row < mRows; ++row) {
            const size_t preset = size_t(std::clamp(int(t.preset[row]), 0, int(w.presetMaps().size()) - 1));
            const DepositMapping m = w.presets().presets()[preset].mapping;
            if (int(row) == mTerrainRow) mTerrainMapping = int(m);
            else mMappings |= m == DepositMapping::Triplanar ? 2u : 1u;
            mShelterInUse |= mShelterIndex[row] >= 0;
        }
    }
    return r;
}

}  // namespace scree::gpu
