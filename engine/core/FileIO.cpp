#include "core/FileIO.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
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
Status fsyncPath(const std::string& path, bool directory) {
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

// Temporary files left by a process that was killed mid-save: ".<stem>.tmp<pid><ext>" whose pid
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
        std::string pid = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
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

std::string tmpPathFor(const fs::path& target) {
    fs::path dir = target.parent_path();
    std::string name = "." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                       target.extension().string();
    return (dir / name).string();
}
}  // namespace

Status writeAtomicWith(const std::string& pathStr, const std::function<Status(const std::string&)>& writer) {
    fs::path target(pathStr);
    if (target.filename().empty()) return makeError(pathStr + ": not a file name");
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return makeError(pathStr + ": folder " + dir.string() + " does not exist");
    const fs::path full = target.parent_path().empty() ? fs::path(".") / target : target;
    removeStaleTemps(full);
    std::string tmp = tmpPathFor(full);

    Status written = writer(tmp);
    if (!written) {
        fs::remove(tmp, ec);
        return written;
    }
    if (Status s = fsyncPath(tmp, false); !s) {
        fs::remove(tmp, ec);
        return s;
    }
    // Keep the previous version as .bak: hard-link it first so the target never disappears.
    if (fs::exists(target, ec)) {
        std::string bak = pathStr + ".bak";
        removeStaleTemps(fs::path(bak));
        std::string bakTmp = tmpPathFor(fs::path(bak));  // ".<name>.tmp<pid>.bak": same clean-up rule
        fs::remove(bakTmp, ec);
        if (::link(pathStr.c_str(), bakTmp.c_str()) == 0) {
            if (::rename(bakTmp.c_str(), bak.c_str()) != 0) fs::remove(bakTmp, ec);
        }
    }
    if (::rename(tmp.c_str(), pathStr.c_str()) != 0) {
        int err = errno;
        fs::remove(tmp, ec);
        return makeError(pathStr + ": cannot replace the file (" + std::strerror(err) + ")");
    }
    return fsyncPath(dir.string(), true);
}

Status writeFileAtomic(const std::string& path, const std::string& bytes) {
    return writeAtomicWith(path, [&](const std::string& tmp) -> Status {
        int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0) return makeError(path + ": cannot create a file in its folder (" + std::strerror(errno) + ")");
        size_t done = 0;
        const unsigned delay = testWriteDelay();
        const size_t chunk = delay ? 4096 : bytes.size();
        while (done < bytes.size()) {
            if (delay && done) ::usleep(delay);
            ssize_t n = ::write(fd, bytes.data() + done, std::min(chunk, bytes.size() - done));
            if (n < 0) {
                if (errno == EINTR) continue;
                int err = errno;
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

}  // namespace scree
