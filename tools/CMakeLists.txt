# Command-line tools. They depend on the engine, never the reverse.
# tools/ToolCli.h: the error and exit-code conventions every tool shares.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_executable(scree-content
  scree-content/main.cpp
  scree-content/RockCage.cpp
  scree-content/Textures.cpp)
target_include_directories(scree-content PRIVATE scree-content)
target_link_libraries(scree-content PRIVATE scree_engine CLI11::CLI11 nlohmann_json::nlohmann_json)

# The generated textures are build outputs (never committed): regenerated when the generator or
# the cage changes. They land in content/textures/ (git-ignored) so scenes find them by the
# relative paths they were written with.
set(SCREE_TEXTURES
  rock_diffuse rock_specular rock_normal rock_cavity detail_diffuse detail_normal
  ground_diffuse ground_normal ground_specular ground_cavity boulder_mask
  rock_diffuse_specular rock_normal_cavity detail_packed ground_diffuse_specular ground_normal_cavity
  stone_diffuse stone_specular
  slab_diffuse slab_specular slab_normal slab_cavity slab_diffuse_specular slab_normal_cavity
  snow_diffuse snow_normal snow_specular snow_packed moss_diffuse moss_normal moss_specular moss_packed
  sand_diffuse sand_normal sand_specular sand_packed dust_diffuse dust_normal dust_specular dust_packed)
list(TRANSFORM SCREE_TEXTURES PREPEND ${SCREE_CONTENT_DIR}/textures/)
list(TRANSFORM SCREE_TEXTURES APPEND .png)
add_custom_command(
  OUTPUT ${SCREE_TEXTURES}
  COMMAND scree-content --cage ${SCREE_CONTENT_DIR}/meshes/rock.obj --slab ${SCREE_CONTENT_DIR}/meshes/slab.obj --out ${SCREE_CONTENT_DIR}/textures
  DEPENDS scree-content ${SCREE_CONTENT_DIR}/meshes/rock.obj ${SCREE_CONTENT_DIR}/meshes/slab.obj
  COMMENT "Generating content textures"
  VERBATIM)
add_custom_target(content ALL DEPENDS ${SCREE_TEXTURES})

add_executable(scree-terrain scree-terrain/main.cpp)
target_link_libraries(scree-terrain PRIVATE scree_engine CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(scree-asset scree-asset/main.cpp)
target_link_libraries(scree-asset PRIVATE scree_engine CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(scree-bake scree-bake/main.cpp)
target_link_libraries(scree-bake PRIVATE scree_engine CLI11::CLI11 TBB::tbb)

add_executable(scree-render scree-render/main.cpp)
target_link_libraries(scree-render PRIVATE scree_engine CLI11::CLI11)
add_dependencies(scree-render content)

add_executable(scree-bench scree-bench/main.cpp scree-bench/FillBench.cpp)
target_link_libraries(scree-bench PRIVATE scree_engine CLI11::CLI11 benchmark::benchmark nlohmann_json::nlohmann_json TBB::tbb)
target_compile_definitions(scree-bench PRIVATE SCREE_CONTENT_DIR_DEFAULT="${SCREE_CONTENT_DIR}" SCREE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SCREE_EXPORT_TOOL="$<TARGET_FILE:scree-export>")
add_dependencies(scree-bench content)

add_executable(scree-export scree-export/main.cpp)
target_link_libraries(scree-export PRIVATE scree_engine CLI11::CLI11)
# The web page's files: tools/web/page (ours) and three.js from npm (tools/web/node_modules, made by tools/setup.sh).
target_compile_definitions(scree-export PRIVATE SCREE_WEB_DIR_DEFAULT="${CMAKE_SOURCE_DIR}/tools/web")
add_dependencies(scree-export content)
add_dependencies(scree-bench scree-export)
