// File access for everything Scree reads and writes. Reads are bounded (a file larger than the
// limit is refused, not loaded); every write goes through writeAtomic(): a temporary file in the
// same folder, fsync, then rename over the target, so a crash leaves the old or the new file,
// never half of one. The previous version is kept as `<file>.bak`.
//
//   auto text = readTextFile("scene.json", kMaxSceneFileBytes);
//   Status s = writeFileAtomic("scene.json", serialized);
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "core/Result.h"

namespace scree {

Result<std::string> readTextFile(const std::string& path, size_t maxBytes);

// Writes `bytes` to `path` atomically (see above).
Status writeFileAtomic(const std::string& path, const std::string& bytes);

// For writers that need a path (e.g. an image library choosing the format by extension): calls
// `writer(tmpPath)` where tmpPath sits in the target's folder and keeps its extension, then
// fsyncs and renames it over `path`. On any failure the temporary file is removed and the
// target is left untouched.
Status writeAtomicWith(const std::string& path, const std::function<Status(const std::string& tmpPath)>& writer);

// Test seam (no privileges needed to simulate a full disk or a read-only file system): a hook that
// the file layer asks before each step of an atomic write. It returns 0 to go on, or an errno value
// that the step then fails with, exactly as if the system call had (ENOSPC, EROFS, EIO, ...).
// `offset` is the byte offset of a Write step (0 for the others). Process-wide; not for production.
enum class FileStep { Create, Write, Sync, Rename };
using FileFaultHook = std::function<int(FileStep step, const std::string& path, size_t offset)>;
void setFileFaultHook(FileFaultHook hook);  // an empty hook removes it

// Joins `relative` onto the folder of `baseFile` unless it is absolute.
std::string resolveRelativeTo(const std::string& baseFile, const std::string& relative);

// The file name's extension, lower-cased, with its dot ("Height.PNG" -> ".png"); "" when none.
std::string lowerExtension(const std::string& path);

}  // namespace scree
