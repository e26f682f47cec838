#include "core/FileIO.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace scree {
namespace fs = std::filesystem;

Result<std::string> readTextFile(const std::string& path, size_t maxBytes) {
    std::error_code ec;
    auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) return makeError(path + ": file not found");
    if (fs::is_directory(status)) return makeError(path + ": is a directory, not a file");
    // A FIFO or device would block or never end.
    if (!fs::is_regular_file(status)) return makeError(path + ": not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
    auto size = fs::file_size(path, ec);
    if (ec) return makeError(path + ": cannot read its size");
    if (size > maxBytes)
        return makeError(path + ": file is " + std::to_string(size) + " bytes, over the limit of " +
                         std::to_string(maxBytes));
    std::string data(size, '\0');
    in.read(data.data(), static_cast<std::streamsize>(size));
    if (static_cast<size_t>(in.gcount()) != size) return makeError(path + ": read failed");
    return data;
}

namespace {
FileFaultHook& faultHook() {
    static FileFaultHook hook;
    return hook;
}
// The errno the test seam injects for this step, or 0.
int injected(FileStep step, const std::string& path, size_t offset = 0) {
    const FileFaultHook& h = faultHook();
    return h ? h(step, path, offset) : 0;
}

Status fsyncPath(const std::string& path, bool directory) {
    if (int e = directory ? 0 : injected(FileStep::Sync, path); e) return makeError(path + ": fsync failed (" + std::strerror(e) + ")");
    int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0) return makeError(path + ": cannot open to sync (" + std::strerror(errno) + ")");
    int rc = ::fsync(fd);
    int err = errno;
    ::close(fd);
    // Some file systems refuse fsync on directories (EINVAL); the rename is still atomic there.
    if (rc != 0 && !(directory && err == EINVAL))
        return makeError(path + ": fsync failed (" + std::strerror(err) + ")");
    return okStatus();
}

// Temporary files left by a process that was killed mid-save: ".<stem>.tmp<pid>-<n><ext>" whose pid
// is no longer running. Removed before the next save of the same file.
void removeStaleTemps(const fs::path& target) {
    std::error_code ec;
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const std::string prefix = "." + target.stem().string() + ".tmp", ext = target.extension().string();
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() + ext.size() || name.compare(0, prefix.size(), prefix) != 0 ||
            name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
            continue;
        std::string mid = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
        size_t dash = mid.find('-');
        std::string pid = mid.substr(0, dash), n = dash == std::string::npos ? "" : mid.substr(dash + 1);
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
        if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos) continue;
        pid_t p = static_cast<pid_t>(std::stol(pid));
        if (p != ::getpid() && ::kill(p, 0) != 0 && errno == ESRCH) fs::remove(it->path(), ec);
    }
}

// Test-only slowdown (the kill test needs saves that take a while): SCREE_TEST_WRITE_DELAY_US
// microseconds after every 4 KiB written.
unsigned testWriteDelay() {
    const char* e = std::getenv("SCREE_TEST_WRITE_DELAY_US");
    return e ? static_cast<unsigned>(std::strtoul(e, nullptr, 10)) : 0u;
}

// ".<stem>.tmp<pid>-<n><ext>": the stale-temp rule reads the pid back; n, a per-process counter,
// keeps concurrent saves of one file (two threads) apart.
std::string tmpPathFor(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    fs::path dir = target.parent_path();
    std::string name = "." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                       "-" + std::to_string(counter++) + target.extension().string();
    return (dir / name).string();
}
}  // namespace

void setFileFaultHook(FileFaultHook hook) { faultHook() = std::move(hook); }

Status writeAtomicWith(const std::string& pathStr, const std::function<Status(const std::string&)>& writer) {
    fs::path target(pathStr);
    if (target.filename().empty()) return makeError(pathStr + ": not a file name");
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return makeError(pathStr + ": folder " + dir.string() + " does not exist");
    const fs::path full = target.parent_path().empty() ? fs::path(".") / target : target;
    removeStaleTemps(full);
    std::string tmp = tmpPathFor(full);

    // A file system that refuses new files (read-only, no permission) fails here for every writer.
    if (int e = injected(FileStep::Create, tmp); e)
        return makeError(pathStr + ": cannot create a file in its folder (" + std::strerror(e) + ")");
    Status written = writer(tmp);
    if (!written) {
        fs::remove(tmp, ec);
        return written;
    }
    if (Status s = fsyncPath(tmp, false); !s) {
        fs::remove(tmp, ec);
        return s;
    }
    // Keep the previous version as .bak. A hard link to the old file is made first (a copy where
    // the file system has no hard links); it only replaces the old .bak once the new file is in
    // place, so a failed save loses no backup either.
    std::string bak = pathStr + ".bak", bakTmp;
    struct stat old {};
    const bool hadTarget = ::stat(pathStr.c_str(), &old) == 0;
    if (hadTarget) {
        ::chmod(tmp.c_str(), old.st_mode & 07777);  // a saved file keeps its permissions
        removeStaleTemps(fs::path(bak));
        bakTmp = tmpPathFor(fs::path(bak));
        fs::remove(bakTmp, ec);
        if (::link(pathStr.c_str(), bakTmp.c_str()) != 0) {
            std::error_code cec;
            if (!fs::copy_file(pathStr, bakTmp, fs::copy_options::overwrite_existing, cec)) bakTmp.clear();
            else if (Status s = fsyncPath(bakTmp, false); !s) bakTmp.clear();
        }
    }
    const int renameFault = injected(FileStep::Rename, pathStr);
    if (renameFault != 0 || ::rename(tmp.c_str(), pathStr.c_str()) != 0) {
        int err = renameFault ? renameFault : errno;
        fs::remove(tmp, ec);
        if (!bakTmp.empty()) fs::remove(bakTmp, ec);
        return makeError(pathStr + ": cannot replace the file (" + std::strerror(err) + ")");
    }
    if (!bakTmp.empty() && ::rename(bakTmp.c_str(), bak.c_str()) != 0) fs::remove(bakTmp, ec);
    return fsyncPath(dir.string(), true);
}

Status writeFileAtomic(const std::string& path, const std::string& bytes) {
    return writeAtomicWith(path, [&](const std::string& tmp) -> Status {
        int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (fd < 0) return makeError(path + ": cannot create a file in its folder (" + std::strerror(errno) + ")");
        size_t done = 0;
        const unsigned delay = testWriteDelay();
        // 64 KiB writes (4 KiB when slowed down for the kill test): a fault can strike mid-file.
        const size_t chunk = delay ? 4096 : 65536;
        while (done < bytes.size()) {
            if (delay && done) ::usleep(delay);
            const int fault = injected(FileStep::Write, tmp, done);
            ssize_t n = fault ? -1 : ::write(fd, bytes.data() + done, std::min(chunk, bytes.size() - done));
            if (n < 0) {
                if (!fault && errno == EINTR) continue;
                int err = fault ? fault : errno;
                ::close(fd);
                return makeError(path + ": write failed (" + std::strerror(err) + ")");
            }
            done += static_cast<size_t>(n);
        }
        if (::close(fd) != 0) return makeError(path + ": write failed on close (" + std::strerror(errno) + ")");
        return okStatus();
    });
}

std::string resolveRelativeTo(const std::string& baseFile, const std::string& relative) {
    fs::path rel(relative);
    if (rel.is_absolute()) return rel.lexically_normal().string();
    return (fs::path(baseFile).parent_path() / rel).lexically_normal().string();
}

std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

}  // namespace scree
