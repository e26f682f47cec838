# libFuzzer targets for every parser of untrusted input (configure with -DSCREE_FUZZ=ON and
# clang-14; tools/fuzz.sh does it). Only the engine sources that parse files are built, with
# ASan + UBSan and fuzzer coverage, so header-only third-party parsers (nlohmann-json,
# tinygltf) are instrumented with them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SCREE_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
endif()
set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(E ${CMAKE_SOURCE_DIR}/engine)
add_library(scree_fuzz_engine STATIC
  ${E}/core/Log.cpp ${E}/core/Progress.cpp ${E}/core/FileIO.cpp ${E}/core/Json.cpp ${E}/core/Noise.cpp ${E}/core/Property.cpp ${E}/core/PropertyJson.cpp
  ${E}/deposit/DepositParams.cpp ${E}/deposit/DepositJson.cpp ${E}/deposit/Preset.cpp ${E}/asset/Mesh.cpp ${E}/asset/ObjImport.cpp
  ${E}/asset/GltfImport.cpp ${E}/asset/MeshImport.cpp ${E}/asset/Polygon.cpp ${E}/asset/UvAtlas.cpp ${E}/asset/TinyGltfImpl.cpp
  ${E}/asset/Subdivision.cpp ${E}/asset/Image.cpp ${E}/terrain/Heightfield.cpp ${E}/terrain/Erosion.cpp ${E}/scatter/Scatter.cpp ${E}/scatter/ScatterLayer.cpp ${E}/scatter/Poisson.cpp
  ${E}/anim/Curve.cpp ${E}/scene/Scene.cpp ${E}/scene/TimelineJson.cpp ${E}/scene/Address.cpp ${E}/scene/Kinds.cpp)
# The engine's headers through the same per-folder include links as the normal build.
foreach(m core asset deposit terrain scatter anim scene)
  set(dir ${CMAKE_BINARY_DIR}/include/${m})
  file(MAKE_DIRECTORY ${dir})
  if(NOT EXISTS ${dir}/${m})
    file(CREATE_LINK ${E}/${m} ${dir}/${m} SYMBOLIC)
  endif()
  target_include_directories(scree_fuzz_engine PUBLIC ${dir})
endforeach()
target_include_directories(scree_fuzz_engine PRIVATE ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(scree_fuzz_engine PRIVATE SCREE_PRESET_DIR="${SCREE_CONTENT_DIR}/presets")
target_compile_definitions(scree_fuzz_engine PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_compile_options(scree_fuzz_engine PRIVATE ${FUZZ_FLAGS})
target_link_libraries(scree_fuzz_engine PUBLIC glm::glm nlohmann_json::nlohmann_json Scree::OpenSubdiv Scree::OpenImageIO TBB::tbb)

foreach(t scene obj gltf image)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_compile_options(fuzz_${t} PRIVATE ${FUZZ_FLAGS})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${t} PRIVATE scree_fuzz_engine)
endforeach()
