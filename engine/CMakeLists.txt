# The engine: one static library per folder, each linking only the folders below it (docs/ARCHITECTURE.md, "Folders and what each may include").
# The layering is enforced by the include paths: a folder's headers are reachable only through
# build/include/<folder>/<folder> (a link to the source folder), and a library sees only its own
# and its dependencies' include folders. A wrong-way include ("render/Renderer.h" from scene/) is
# a compile error (the layering_probe test shows it). No window, no UI here.
#
#   core   <- asset <- terrain <- scatter <- scene <- world <- render
#          <- deposit <-------------'                  bake <- asset
#          <- anim (curves) <-----------------'         export <- world
set(SCREE_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)

function(scree_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE" ${ARGN})
  set(dir ${SCREE_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${dir})
  if(NOT EXISTS ${dir}/${name})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${dir}/${name} SYMBOLIC)
  endif()
  add_library(scree_${name} STATIC ${M_SOURCES})
  target_include_directories(scree_${name} PUBLIC ${dir})
  foreach(d IN LISTS M_DEPS)
    target_link_libraries(scree_${name} PUBLIC scree_${d})
  endforeach()
  target_link_libraries(scree_${name} PRIVATE ${M_PRIVATE})
endfunction()

scree_module(core SOURCES core/Log.cpp core/Progress.cpp core/Noise.cpp core/FileIO.cpp core/Json.cpp core/Property.cpp core/PropertyJson.cpp
  PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(scree_core PUBLIC glm::glm Threads::Threads)

scree_module(asset SOURCES asset/Mesh.cpp asset/ObjImport.cpp asset/GltfImport.cpp asset/MeshImport.cpp asset/Polygon.cpp asset/UvAtlas.cpp asset/TinyGltfImpl.cpp asset/MeshInfo.cpp asset/MeshExport.cpp
  asset/Subdivision.cpp asset/Image.cpp asset/UvRaster.cpp asset/LodChain.cpp
  DEPS core PRIVATE Scree::OpenSubdiv Scree::OpenImageIO nlohmann_json::nlohmann_json meshoptimizer::meshoptimizer)
set(SCREE_TINYGLTF_DEFS TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE CACHE INTERNAL "")
target_compile_definitions(scree_asset PUBLIC ${SCREE_TINYGLTF_DEFS})

scree_module(deposit SOURCES deposit/DepositParams.cpp deposit/DepositJson.cpp deposit/Preset.cpp
  DEPS core PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(scree_deposit PRIVATE SCREE_PRESET_DIR="${SCREE_CONTENT_DIR}/presets")

scree_module(terrain SOURCES terrain/Heightfield.cpp terrain/Erosion.cpp terrain/HeightmapIO.cpp DEPS core asset)

scree_module(anim SOURCES anim/Curve.cpp DEPS core)

scree_module(scatter SOURCES scatter/Scatter.cpp scatter/PlacementPlan.cpp scatter/ScatterLayer.cpp scatter/Poisson.cpp DEPS core asset terrain deposit PRIVATE TBB::tbb)

scree_module(scene SOURCES scene/Scene.cpp scene/Kinds.cpp scene/Address.cpp scene/Edit.cpp scene/History.cpp scene/TimelineJson.cpp
  DEPS core anim deposit terrain scatter PRIVATE nlohmann_json::nlohmann_json)

scree_module(world SOURCES world/AssetCache.cpp world/World.cpp world/WorldUpdate.cpp world/Animation.cpp DEPS anim scene asset terrain scatter deposit PRIVATE TBB::tbb)

scree_module(render SOURCES
  render/GlContext.cpp render/GlfwContext.cpp render/ShaderLibrary.cpp render/ShaderVariants.cpp render/GpuResources.cpp
  render/InstanceBuffer.cpp render/TerrainPatches.cpp render/Culling.cpp render/GpuCull.cpp render/DepthPasses.cpp render/RenderTarget.cpp
  render/Picking.cpp render/Impostors.cpp render/Output.cpp render/FillProbe.cpp render/InstanceLayout.cpp render/LayoutProbe.cpp render/Renderer.cpp render/UiImage.cpp
  DEPS world PRIVATE PkgConfig::EPOXY PkgConfig::EGL glfw)
target_compile_definitions(scree_render PRIVATE SCREE_SHADER_DIR="${SCREE_SHADER_DIR}")

scree_module(bake SOURCES bake/Bake.cpp bake/BakeJob.cpp DEPS asset PRIVATE OpenVDB::openvdb TBB::tbb nlohmann_json::nlohmann_json)

# The level out: glTF with EXT_mesh_gpu_instancing, the instance table, the check of an export.
scree_module(export SOURCES export/LevelExport.cpp export/ExportCommon.cpp export/InstanceTable.cpp export/ExportRead.cpp DEPS world PRIVATE nlohmann_json::nlohmann_json)

# Everything, for the tools and tests that use the whole engine.
add_library(scree_engine INTERFACE)
target_link_libraries(scree_engine INTERFACE scree_render scree_bake scree_export)
