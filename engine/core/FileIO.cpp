#include "core/FileIO.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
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
    std::string tmp = tmpPathFor(target.parent_path().empty() ? fs::path(".") / target : target);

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
        std::string bakTmp = bak + ".tmp" + std::to_string(::getpid());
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
        while (done < bytes.size()) {
            ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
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
