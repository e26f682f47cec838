# scree_engine: everything the editor and the tools share. No window, no UI.
# GL calls live only in render/; OpenVDB only in bake/ (its headers are slow to compile).
add_library(scree_engine STATIC
  core/Log.cpp
  core/Noise.cpp
  core/FileIO.cpp
  core/Json.cpp
  deposit/DepositParams.cpp
  deposit/Preset.cpp
  asset/Mesh.cpp
  asset/ObjImport.cpp
  asset/Subdivision.cpp
  asset/Image.cpp
  asset/UvRaster.cpp
  terrain/Heightfield.cpp
  terrain/Erosion.cpp
  terrain/HeightmapIO.cpp
  scatter/Scatter.cpp
  scene/Scene.cpp
  scene/SceneAssets.cpp
  render/GlContext.cpp
  render/ShaderLibrary.cpp
  render/Renderer.cpp
  bake/CavityBake.cpp
)
target_include_directories(scree_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(scree_engine PRIVATE ${TINYOBJ_INCLUDE_DIR})
target_compile_definitions(scree_engine PUBLIC
  SCREE_SHADER_DIR="${SCREE_SHADER_DIR}"
  SCREE_PRESET_DIR="${SCREE_CONTENT_DIR}/presets")
target_link_libraries(scree_engine
  PUBLIC glm::glm nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE Scree::OpenSubdiv Scree::OpenImageIO PkgConfig::EPOXY PkgConfig::EGL OpenVDB::openvdb)
