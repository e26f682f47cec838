// The Poisson-disk candidates every layer thins (scatter/Scatter.h, poissonDisk): Bridson's
// algorithm with Roberts' annulus sampling, as one front over the square (the "sweep" of format 3
// and earlier) or in 32x32-cell tiles filled in parallel, four passes of a 2x2 colouring, each
// tile with its own generator (the same points with any number of threads).
#include "scatter/Scatter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

#include "core/Rng.h"

namespace scree {

// [SECTION] Poisson disk
namespace {

// The background grid of Bridson's algorithm: cells of r/sqrt(2), at most one point each; a cell
// stores the point itself (x = +inf: empty), which saves an indirection per test, the hot loop.
class PoissonGrid {
public:
    PoissonGrid(float size, float r) : half(0.5f * size), cell(r / std::sqrt(2.f)), r2(r * r) {
        n = std::max(1, int(std::ceil(size / cell)));
        invCell = 1.f / cell;
        cells.assign(size_t(n) * size_t(n), glm::vec2(INFINITY, 0.f));
    }
    int cellIndex(float v) const { return std::clamp(int((v + half) * invCell), 0, n - 1); }
    bool occupied(int x, int y, glm::vec2 p) const {
        glm::vec2 d = cells[size_t(y) * size_t(n) + size_t(x)] - p;
        return d.x * d.x + d.y * d.y < r2;  // false for an empty cell (inf)
    }
    // Any point within r of p lies in the 5x5 cells around p's cell (corners excluded). The 3x3
    // core, where a conflict is most likely, is tested first; failures are the common case.
    bool fits(glm::vec2 p) const {
        if (p.x < -half || p.x >= half || p.y < -half || p.y >= half) return false;
        int cx = cellIndex(p.x), cy = cellIndex(p.y);
        if (occupied(cx, cy, p)) return false;  // the likeliest conflict, one load
        if (cx >= 2 && cy >= 2 && cx < n - 2 && cy < n - 2) {
            // Branch-free over the 5x5 block (the corners are further than r, harmless). This
            // loop is ~40% of the time: about 0.6 us per point on this machine's EPYC core.
            float m = r2;
            for (int y = cy - 2; y <= cy + 2; ++y) {
                const glm::vec2* row = &cells[size_t(y) * size_t(n) + size_t(cx - 2)];
                for (int x = 0; x < 5; ++x) {
                    float dx = row[x].x - p.x, dy = row[x].y - p.y;
                    m = std::min(m, dx * dx + dy * dy);
                }
            }
            return m >= r2;
        }
        int x0 = std::max(cx - 2, 0), x1 = std::min(cx + 2, n - 1);
        int y0 = std::max(cy - 2, 0), y1 = std::min(cy + 2, n - 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if (occupied(x, y, p)) return false;
        return true;
    }
    void set(glm::vec2 p) { cells[size_t(cellIndex(p.y)) * size_t(n) + size_t(cellIndex(p.x))] = p; }

    float half, cell, r2, invCell;
    int n;
    std::vector<glm::vec2> cells;
};

Status checkPoisson(float size, float r, double& expected) {
    if (!(size > 0.f) || !std::isfinite(size)) return makeError("poisson disk: size must be positive");
    if (!(r > 0.f) || !std::isfinite(r)) return makeError("poisson disk: spacing must be positive");
    // A maximal Poisson-disk set holds about 0.7 / r² points per unit area.
    expected = 0.7 * double(size) * double(size) / (double(r) * double(r));
    if (expected > double(kMaxScatterCandidates))
        return makeError("spacing " + std::to_string(r) + " m over a " + std::to_string(int(size)) + " m square needs about " +
                         std::to_string(size_t(expected)) + " candidates, over the limit of " +
                         std::to_string(kMaxScatterCandidates) + "; raise the spacing");
    return okStatus();
}

// One front over the whole square (the layouts of scenes up to version 3).
std::vector<glm::vec2> poissonSweep(float size, float r, uint32_t seed, int k, double expected) {
    PoissonGrid grid(size, r);
    const int n = grid.n;
    const float half = grid.half, cell = grid.cell;
    std::vector<glm::vec2> pts;
    pts.reserve(size_t(expected * 1.1) + 16);
    // Active points are taken from the lowest grid row that has one (a bucket per row) rather than
    // at random: the result is as valid a maximal Poisson-disk set, but the front sweeps the square
    // row by row, so the grid rows it tests stay in cache (random picks missed the cache on large
    // squares and took 3x longer).
    std::vector<std::vector<uint32_t>> buckets(static_cast<size_t>(n));
    int minRow = n;
    Rng rng(seed, 0x9015501DDull);
    const float dist = r * 1.0001f;
    const float stepAngle = 6.28318531f / float(k);
    const float cs = std::cos(stepAngle), sn = std::sin(stepAngle);
    auto add = [&](glm::vec2 p) {
        int row = grid.cellIndex(p.y);
        grid.set(p);
        buckets[size_t(row)].push_back(uint32_t(pts.size()));
        minRow = std::min(minRow, row);
        pts.push_back(p);
    };
    add({rng.uniform(-half, half), -half + rng.uniform(0.f, cell)});
    // Each active point is visited once: all k candidates around it are tried (a candidate is
    // tested against the ones accepted before it), then the point is retired. This is Roberts'
    // formulation; k fits per point instead of Bridson's retry rounds.
    while (true) {
        while (minRow < n && buckets[size_t(minRow)].empty()) ++minRow;
        if (minRow >= n) break;
        std::vector<uint32_t>& bucket = buckets[size_t(minRow)];
        const uint32_t current = bucket.back();
        bucket.pop_back();
        const glm::vec2 p = pts[current];
        float a = rng.uniform(0.f, 6.28318531f);
        glm::vec2 dir(std::cos(a), std::sin(a));
        for (int j = 0; j < k; ++j) {
            glm::vec2 c = p + dir * dist;
            if (grid.fits(c)) add(c);
            dir = glm::vec2(dir.x * cs - dir.y * sn, dir.x * sn + dir.y * cs);
        }
    }
    return pts;
}

// Tiles of kTileCells² grid cells, filled in four passes (a 2x2 colouring: tiles of one pass
// never touch, not even at a corner), the tiles of a pass in parallel. A tile's points stay in
// the tile and are tested against the grid, where the tiles of earlier passes are complete and
// those of later passes empty, so the result does not depend on which thread fills which tile or
// when. Each tile has its own generator; within a tile, a sweep over its cells starts a front
// wherever a cell can still take a point, so the set is maximal. Candidate ids: tile by tile in
// row-major order, then in the order the tile made them.
constexpr int kTileCells = 32;

std::vector<glm::vec2> poissonTiles(float size, float r, uint32_t seed, int k, double expected) {
    PoissonGrid grid(size, r);
    const int n = grid.n, tiles = (n + kTileCells - 1) / kTileCells;
    const float half = grid.half, cell = grid.cell;
    const float dist = r * 1.0001f;
    const float stepAngle = 6.28318531f / float(k);
    const float cs = std::cos(stepAngle), sn = std::sin(stepAngle);
    std::vector<std::vector<glm::vec2>> perTile(size_t(tiles) * size_t(tiles));
    auto fillTile = [&](int tx, int ty) {
        std::vector<glm::vec2>& pts = perTile[size_t(ty) * size_t(tiles) + size_t(tx)];
        pts.reserve(size_t(expected / (double(tiles) * tiles) * 1.2) + 8);
        Rng rng(splitmix64((uint64_t(seed) << 32) ^ uint64_t(ty * tiles + tx)), 0x711E5EEDull);
        const int cx0 = tx * kTileCells, cy0 = ty * kTileCells;
        const int cx1 = std::min(n, cx0 + kTileCells), cy1 = std::min(n, cy0 + kTileCells);
        // A point belongs to the tile that holds its grid cell. Membership is decided by the same
        // cellIndex() that set() writes with, never by comparing world coordinates with the
        // tile's edges: on a kilometre square the two roundings disagree for points on an edge,
        // and a point then landed in a row outside its tile's buckets (a crash at 10^6).
        auto inside = [&](glm::vec2 p) {
            const int ix = grid.cellIndex(p.x), iy = grid.cellIndex(p.y);
            return ix >= cx0 && ix < cx1 && iy >= cy0 && iy < cy1;
        };
        std::vector<std::vector<uint32_t>> buckets(size_t(cy1 - cy0));
        int minRow = cy1 - cy0;
        auto add = [&](glm::vec2 p) {
            const int row = grid.cellIndex(p.y) - cy0;
            grid.set(p);
            buckets[size_t(row)].push_back(uint32_t(pts.size()));
            minRow = std::min(minRow, row);
            pts.push_back(p);
        };
        auto front = [&] {
            while (true) {
                while (minRow < cy1 - cy0 && buckets[size_t(minRow)].empty()) ++minRow;
                if (minRow >= cy1 - cy0) return;
                std::vector<uint32_t>& bucket = buckets[size_t(minRow)];
                const uint32_t current = bucket.back();
                bucket.pop_back();
                const glm::vec2 p = pts[current];
                float a = rng.uniform(0.f, 6.28318531f);
                glm::vec2 dir(std::cos(a), std::sin(a));
                for (int j = 0; j < k; ++j) {
                    glm::vec2 c = p + dir * dist;
                    if (inside(c) && grid.fits(c)) add(c);
                    dir = glm::vec2(dir.x * cs - dir.y * sn, dir.x * sn + dir.y * cs);
                }
            }
        };
        for (int cy = cy0; cy < cy1; ++cy)
            for (int cx = cx0; cx < cx1; ++cx) {
                if (grid.cells[size_t(cy) * size_t(n) + size_t(cx)].x != INFINITY) continue;
                for (int attempt = 0; attempt < 4; ++attempt) {
                    glm::vec2 p(-half + (float(cx) + rng.uniform()) * cell, -half + (float(cy) + rng.uniform()) * cell);
                    if (!inside(p) || !grid.fits(p)) continue;
                    add(p);
                    front();
                    break;
                }
            }
    };
    for (int pass = 0; pass < 4; ++pass) {
        const int ox = pass & 1, oy = pass >> 1;
        const int across = (tiles - ox + 1) / 2, down = (tiles - oy + 1) / 2;
        tbb::parallel_for(tbb::blocked_range<int>(0, across * down), [&](const tbb::blocked_range<int>& range) {
            for (int t = range.begin(); t != range.end(); ++t) fillTile(ox + 2 * (t % across), oy + 2 * (t / across));
        });
    }
    std::vector<glm::vec2> pts;
    size_t total = 0;
    for (const auto& t : perTile) total += t.size();
    pts.reserve(total);
    for (const auto& t : perTile) pts.insert(pts.end(), t.begin(), t.end());
    return pts;
}

}  // namespace

Result<std::vector<glm::vec2>> poissonDisk(float size, float r, uint32_t seed, PoissonMode mode, int k) {
    double expected = 0;
    if (Status s = checkPoisson(size, r, expected); !s) return s.takeError();
    return mode == PoissonMode::Sweep ? poissonSweep(size, r, seed, k, expected) : poissonTiles(size, r, seed, k, expected);
}

}  // namespace scree
