// What a mesh reader is asked for and what it tells back (the notes a user sees in `scree-asset
// info` and the editor's Assets tab: what was ignored, generated or repaired).
#pragma once
#include <string>
#include <vector>

namespace scree {

struct MeshImportOptions {
    // One object, group (OBJ "o"/"g") or mesh/node (glTF) by name; empty: all of them, merged.
    std::string object;
    // Faces without texture coordinates get generated ones (asset/UvAtlas.h). Off only for tests
    // and tools that look at the file as it is.
    bool generateUvs = true;
};

struct ImportReport {
    std::vector<std::string> objects;  // the names found, in file order (for "pick one by name")
    std::vector<std::string> notes;    // one line each: what was ignored, generated or repaired
    void note(std::string line) {
        for (const std::string& n : notes)
            if (n == line) return;
        notes.push_back(std::move(line));
    }
};

}  // namespace scree
