# Every dependency is a Debian 12 package, found as an imported target. Where a package's own
# CMake config is broken on Debian 12 (see docs/ARCHITECTURE.md, "Debian 12 packaging notes") we build the imported target ourselves.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# OpenSubdiv: the packaged config references static libraries that are not shipped.
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
add_library(Scree::OpenSubdiv INTERFACE IMPORTED)
target_include_directories(Scree::OpenSubdiv INTERFACE ${OSD_INCLUDE_DIR})
target_link_libraries(Scree::OpenSubdiv INTERFACE ${OSD_CPU_LIBRARY})

# OpenImageIO: its CMake target lists /usr/include/opencv4, absent without OpenCV; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_library(Scree::OpenImageIO ALIAS PkgConfig::OIIO)

# EGL + GL through libepoxy (GLEW cannot initialise on an EGL context).
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)

# OpenVDB ships FindOpenVDB.cmake in its own cmake folder.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)

# tinygltf (glTF 2.0 reading and writing): header use, the implementation compiled by us
# (engine/asset/TinyGltfImpl.cpp) so it is built with our flags and sanitizers; only the header
# path is taken from the package. OBJ is read by our own parser (asset/ObjImport.h says why
# tinyobjloader no longer is).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

# GLFW: the window context (render/GlfwContext.cpp); Dear ImGui only for the editor.
find_package(glfw3 REQUIRED)
if(SCREE_BUILD_EDITOR AND EXISTS ${CMAKE_SOURCE_DIR}/editor/CMakeLists.txt)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()
# meshoptimizer: the rocks' simplified LODs below the coarsest subdivision (asset/LodChain.cpp).
find_package(meshoptimizer REQUIRED)
# TBB (installed with OpenVDB): the scatter's and the world's parallel loops.
find_package(TBB REQUIRED)

if(SCREE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
