# Tests are named by what they need (Magnum's convention): *Test needs nothing, *GLTest needs an
# EGL context (llvmpipe in CI), cli_* runs the built tools.
include(GoogleTest)

add_executable(scree_tests
  SceneTest.cpp
  ObjImportTest.cpp
  SubdivisionTest.cpp
  CoreTest.cpp)
target_link_libraries(scree_tests PRIVATE scree_engine GTest::gtest_main)
target_compile_definitions(scree_tests PRIVATE
  SCREE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCREE_CONTENT_DIR="${SCREE_CONTENT_DIR}")
gtest_discover_tests(scree_tests DISCOVERY_TIMEOUT 60)

add_executable(scree_gl_tests RenderGLTest.cpp GoldenImage.cpp)
target_link_libraries(scree_gl_tests PRIVATE scree_engine GTest::gtest_main Scree::OpenImageIO)
target_compile_definitions(scree_gl_tests PRIVATE
  SCREE_CONTENT_DIR="${SCREE_CONTENT_DIR}"
  SCREE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SCREE_SHADER_SOURCE_DIR="${SCREE_SHADER_DIR}")
add_dependencies(scree_gl_tests content)
gtest_discover_tests(scree_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

add_test(NAME cli_render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_test.sh
  $<TARGET_FILE:scree-render> ${SCREE_CONTENT_DIR}/scenes/default.json ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(cli_render PROPERTIES LABELS cli)
