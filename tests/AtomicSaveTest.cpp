// Atomic saves: a save killed at any point leaves the complete old or the complete new file; a
// save that fails (disk full, read-only folder) reports a clear error, leaves the original
// untouched and no temporary file behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/FileIO.h"
#include "asset/Image.h"
#include "core/Rng.h"
#include "scene/Scene.h"

extern char** environ;
using namespace scree;
namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("scree_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

bool allOf(const std::string& s, size_t n, char c) { return s.size() == n && s.find_first_not_of(c) == std::string::npos; }

int tempFiles(const fs::path& dir) {
    int n = 0;
    for (auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos) ++n;
    return n;
}
}  // namespace

TEST(AtomicSave, SigkillAtRandomPointsNeverLeavesAPartialFile) {
    fs::path dir = freshDir("kill");
    const std::string file = (dir / "scene.json").string();
    const size_t size = 256 * 1024;  // 64 chunks of 4 KiB with a delay after each: ~15 ms a save
    ASSERT_TRUE(writeFileAtomic(file, std::string(size, 'A')));
    setenv("SCREE_TEST_WRITE_DELAY_US", "200", 1);
    // Time one whole save (process start-up included; sanitizer builds start slower), then kill
    // at uniformly random moments over 1.2 times that span: before the first byte, mid-write,
    // around the rename, after.
    auto runHelper = [&](char mark) {
        std::string sizeArg = std::to_string(size), m(1, mark);
        char* argv[] = {const_cast<char*>(SCREE_SAVE_HELPER), const_cast<char*>(file.c_str()), sizeArg.data(), m.data(), nullptr};
        pid_t pid = 0;
        EXPECT_EQ(posix_spawn(&pid, SCREE_SAVE_HELPER, nullptr, nullptr, argv, environ), 0);
        return pid;
    };
    auto t0 = std::chrono::steady_clock::now();
    int st = 0;
    ::waitpid(runHelper('A'), &st, 0);
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    const auto span = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
    const uint32_t window = uint32_t(span.count() * 12 / 10);
    Rng rng(2024);
    char current = 'A';
    int intact = 0, killedMidway = 0, completed = 0;
    const int trials = 100;
    for (int t = 0; t < trials; ++t) {
        char next = current == 'A' ? 'B' : 'A';
        pid_t pid = runHelper(next);
        std::this_thread::sleep_for(std::chrono::microseconds(rng.below(window)));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        if (WIFSIGNALED(status)) ++killedMidway;
        Result<std::string> now = readTextFile(file, size * 2);
        ASSERT_TRUE(now) << now.error();
        if (allOf(*now, size, current)) {
            ++intact;
        } else if (allOf(*now, size, next)) {
            ++intact;
            ++completed;
            current = next;
        } else {
            ADD_FAILURE() << "trial " << t << ": file is neither the old nor the new version (" << now->size() << " bytes)";
        }
        // The backup, when present, is always a complete version too.
        if (fs::exists(file + ".bak")) {
            Result<std::string> bak = readTextFile(file + ".bak", size * 2);
            ASSERT_TRUE(bak);
            EXPECT_TRUE(allOf(*bak, size, 'A') || allOf(*bak, size, 'B')) << "trial " << t;
        }
    }
    unsetenv("SCREE_TEST_WRITE_DELAY_US");
    EXPECT_EQ(intact, trials);
    EXPECT_GT(trials - completed, 0) << "some kills must interrupt a save before it replaces the file";
    EXPECT_GT(completed, 0) << "some saves must complete";
    std::printf("[ kill test ] intact in %d/%d trials; %d processes killed, %d saves completed (save takes %lld us)\n",
                intact, trials, killedMidway, completed, static_cast<long long>(span.count()));
    // The next save clears the temporaries that killed saves left behind.
    ASSERT_TRUE(writeFileAtomic(file, std::string(size, 'C')));
    EXPECT_EQ(tempFiles(dir), 0);
    fs::remove_all(dir);
}

TEST(AtomicSave, DiskFullLeavesOriginalAndNoTemp) {
    // A per-process file-size limit makes write() fail with EFBIG just like a full disk, and needs
    // no privileges.
    fs::path dir = freshDir("full");
    const std::string file = (dir / "scene.json").string();
    ASSERT_TRUE(writeFileAtomic(file, "original"));
    struct rlimit old {};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    struct rlimit small = old;
    small.rlim_cur = 64 * 1024;
    auto oldHandler = signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    Status s = writeFileAtomic(file, std::string(1 << 20, 'x'));
    setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, oldHandler);
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().rfind(file + ": write failed", 0), 0u) << s.error();
    EXPECT_EQ(*readTextFile(file, 100), "original");
    EXPECT_EQ(tempFiles(dir), 0);
    fs::remove_all(dir);
}

namespace {
// Injects `err` at every `step` of an atomic write (from the `from`-th byte for Write steps),
// through the file layer's seam; removed when the guard goes.
struct Fault {
    Fault(FileStep step, int err, size_t from = 0) {
        setFileFaultHook([=](FileStep s, const std::string&, size_t offset) { return s == step && offset >= from ? err : 0; });
    }
    ~Fault() { setFileFaultHook({}); }
};
}  // namespace

TEST(AtomicSave, FullDiskMidFileLeavesOriginalBackupAndNoTemp) {
    fs::path dir = freshDir("enospc");
    const std::string file = (dir / "scene.json").string();
    ASSERT_TRUE(writeFileAtomic(file, "first"));
    ASSERT_TRUE(writeFileAtomic(file, "original"));  // .bak now holds "first"
    Status full = okStatus();
    {
        Fault f(FileStep::Write, ENOSPC, 65536);  // the disk fills after the first 64 KiB
        full = writeFileAtomic(file, std::string(1 << 20, 'x'));
    }
    ASSERT_FALSE(full);
    EXPECT_EQ(full.error(), file + ": write failed (No space left on device)");
    EXPECT_EQ(*readTextFile(file, 100), "original");
    EXPECT_EQ(*readTextFile(file + ".bak", 100), "first");
    EXPECT_EQ(tempFiles(dir), 0);
    // fsync failing (EIO at the end) is a failed save as well.
    {
        Fault f(FileStep::Sync, EIO);
        Status s = writeFileAtomic(file, "new");
        ASSERT_FALSE(s);
        EXPECT_NE(s.error().find("fsync failed (Input/output error)"), std::string::npos) << s.error();
    }
    EXPECT_EQ(*readTextFile(file, 100), "original");
    EXPECT_EQ(tempFiles(dir), 0);
    fs::remove_all(dir);
}

TEST(AtomicSave, ReadOnlyFolderRefusesSceneAndImageSaves) {
    fs::path dir = freshDir("erofs");
    const std::string file = (dir / "scene.json").string(), png = (dir / "render.png").string();
    ASSERT_TRUE(writeFileAtomic(file, "original"));
    Result<Scene> scene = loadScene(std::string(SCREE_CONTENT_DIR) + "/scenes/default.json");
    ASSERT_TRUE(scene) << scene.error();
    Fault f(FileStep::Create, EROFS);
    Status ro = saveScene(*scene, file);
    ASSERT_FALSE(ro);
    EXPECT_EQ(ro.error(), file + ": cannot create a file in its folder (Read-only file system)");
    EXPECT_EQ(*readTextFile(file, 100), "original");
    // Images go through the same path (OpenImageIO writes the temporary file).
    Image img(4, 4, 3);
    Status is = saveImage(png, img);
    ASSERT_FALSE(is);
    EXPECT_NE(is.error().find("Read-only file system"), std::string::npos) << is.error();
    EXPECT_FALSE(fs::exists(png));
    EXPECT_EQ(tempFiles(dir), 0);
    fs::remove_all(dir);
}

TEST(AtomicSave, FailedRenameKeepsOriginalAndBackup) {
    fs::path dir = freshDir("rename");
    const std::string file = (dir / "scene.json").string();
    ASSERT_TRUE(writeFileAtomic(file, "first"));
    ASSERT_TRUE(writeFileAtomic(file, "original"));
    {
        Fault f(FileStep::Rename, EXDEV);
        Status s = writeFileAtomic(file, "new");
        ASSERT_FALSE(s);
        EXPECT_EQ(s.error(), file + ": cannot replace the file (Invalid cross-device link)");
    }
    EXPECT_EQ(*readTextFile(file, 100), "original");
    EXPECT_EQ(*readTextFile(file + ".bak", 100), "first");
    EXPECT_EQ(tempFiles(dir), 0);
    fs::remove_all(dir);
}
