// GLSL programs built from files under shaders/: a small `#include "file"` resolver (with #line
// directives so errors point at the right file and line) and variant #defines prepended from a
// list. Programs are cached by (vertex file, fragment file, defines). A compile or link error is
// returned as "shaders/deposit.frag:42: error: ...".
//
//   ShaderLibrary lib(SCREE_SHADER_DIR);
//   Result<unsigned> prog = lib.program("mesh.vert", "deposit.frag", {"DROP_SHADOW"});
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/Result.h"

namespace scree {

class ShaderLibrary {
public:
    explicit ShaderLibrary(std::string directory);
    ~ShaderLibrary();
    ShaderLibrary(const ShaderLibrary&) = delete;
    ShaderLibrary& operator=(const ShaderLibrary&) = delete;

    // Returns the GL program name (owned by the library).
    Result<unsigned> program(const std::string& vertexFile, const std::string& fragmentFile,
                             const std::vector<std::string>& defines = {});
    // A compute program (one file), cached the same way.
    Result<unsigned> computeProgram(const std::string& file, const std::vector<std::string>& defines = {});
    // Forgets every cached program (for live reload); the next program() call rebuilds.
    void clear();
    const std::string& directory() const { return mDir; }

    // The preprocessed source (for tests and debugging); files[] receives the source-string map.
    Result<std::string> preprocess(const std::string& file, const std::vector<std::string>& defines,
                                   std::vector<std::string>& files) const;

private:
    Result<unsigned> compileStage(unsigned stage, const std::string& file, const std::vector<std::string>& defines) const;
    std::string mDir;
    std::map<std::string, unsigned> mPrograms;
};

// The folder with the shader sources: $SCREE_SHADER_DIR, else the one compiled in.
std::string defaultShaderDirectory();

}  // namespace scree
