// Core: the RNG and noise are deterministic; atomic writes keep a backup and never leave temps.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/FileIO.h"
#include "core/Noise.h"
#include "core/Rng.h"

using namespace scree;
namespace fs = std::filesystem;

TEST(Rng, SameSeedSameSequenceOtherSeedDiffers) {
    Rng a(42), b(42), c(43);
    int differ = 0;
    for (int i = 0; i < 1000; ++i) {
        uint32_t x = a.next();
        EXPECT_EQ(x, b.next());
        differ += x != c.next();
    }
    EXPECT_GT(differ, 990);
}

TEST(Rng, UniformAndBelowStayInRangeAndSpreadEvenly) {
    Rng r(7);
    int buckets[10] = {};
    for (int i = 0; i < 100000; ++i) {
        float u = r.uniform();
        ASSERT_GE(u, 0.f);
        ASSERT_LT(u, 1.f);
        uint32_t k = r.below(10);
        ASSERT_LT(k, 10u);
        buckets[k]++;
    }
    for (int b : buckets) EXPECT_NEAR(b, 10000, 500);
}

TEST(Noise, PeriodicNoiseTilesExactly) {
    for (int i = 0; i < 50; ++i) {
        glm::vec2 p(0.37f * float(i), 0.71f * float(i) + 0.2f);
        // Same lattice values; only the float rounding of p + period differs.
        EXPECT_NEAR(gradientNoise2(p, 3, 8), gradientNoise2(p + glm::vec2(8.f, 0.f), 3, 8), 1e-5f);
        EXPECT_NEAR(fbm2(p, {.octaves = 4, .seed = 5}, 4), fbm2(p + glm::vec2(0.f, 4.f), {.octaves = 4, .seed = 5}, 4), 1e-5f);
    }
}

TEST(Noise, StaysInRangeAndVaries) {
    float lo = 1e9f, hi = -1e9f;
    for (int i = 0; i < 2000; ++i) {
        float v = fbm3(glm::vec3(i * 0.13f, i * 0.07f, i * 0.031f), {.seed = 1});
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    EXPECT_GE(lo, -1.f);
    EXPECT_LE(hi, 1.f);
    EXPECT_GT(hi - lo, 0.5f);
}

TEST(FileIO, AtomicWriteReplacesAndKeepsBackup) {
    fs::path dir = fs::temp_directory_path() / ("scree_io_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string f = (dir / "doc.json").string();
    ASSERT_TRUE(writeFileAtomic(f, "old"));
    ASSERT_TRUE(writeFileAtomic(f, "new"));
    EXPECT_EQ(*readTextFile(f, 100), "new");
    EXPECT_EQ(*readTextFile(f + ".bak", 100), "old");
    for (auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    fs::remove_all(dir);
}

TEST(FileIO, FailedWriteLeavesTheOriginalUntouched) {
    // A writer that creates its temporary file and then fails: the original stays, the temporary
    // goes, and the error comes back unchanged. (Disk-full and read-only cases: AtomicSaveTest.)
    fs::path dir = fs::temp_directory_path() / ("scree_fail_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string f = (dir / "doc.json").string();
    ASSERT_TRUE(writeFileAtomic(f, "original"));
    Status s = writeAtomicWith(f, [&](const std::string& tmp) -> Status {
        std::ofstream(tmp) << "half of the new";
        return makeError(f + ": simulated failure");
    });
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error(), f + ": simulated failure");
    EXPECT_EQ(*readTextFile(f, 100), "original");
    for (auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    fs::remove_all(dir);
}

TEST(FileIO, ReadRefusesFifos) {
    fs::path f = fs::temp_directory_path() / ("scree_fifo_" + std::to_string(::getpid()));
    ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
    Result<std::string> r = readTextFile(f.string(), 100);  // must not block
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("not a regular file"), std::string::npos) << r.error();
    fs::remove(f);
}

TEST(FileIO, SaveKeepsPermissions) {
    fs::path dir = fs::temp_directory_path() / ("scree_perm_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string f = (dir / "private.json").string();
    ASSERT_TRUE(writeFileAtomic(f, "a"));
    ::chmod(f.c_str(), 0600);
    ASSERT_TRUE(writeFileAtomic(f, "b"));
    struct stat st {};
    ASSERT_EQ(::stat(f.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    fs::remove_all(dir);
}

TEST(FileIO, ReadRefusesOversizedFiles) {
    fs::path f = fs::temp_directory_path() / ("scree_big_" + std::to_string(::getpid()));
    { std::ofstream(f) << std::string(1000, 'x'); }
    Result<std::string> r = readTextFile(f.string(), 100);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("over the limit"), std::string::npos);
    fs::remove(f);
}
