# Tests are named by what they need (Magnum's convention): *Test needs nothing, *GLTest needs an
# EGL context (llvmpipe in CI), cli_* runs the built tools.
include(GoogleTest)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# A skipped test is a failed test: test_main.cpp (the gtest binaries' main) turns every skip into
# a failure, and tools/test.sh refuses a ctest run that reports any test as skipped or not run.
add_library(scree_test_main STATIC test_main.cpp)
target_link_libraries(scree_test_main PUBLIC GTest::gtest)

# Sanitizer settings travel with the tests, so a plain `ctest` in the sanitizer build behaves
# like CI. Leaks inside the GL driver stack and OpenImageIO are listed in lsan.supp.
set(SAN_ENV "")
if(SCREE_SANITIZE)
  set(SAN_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
              "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
              "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1")
endif()

add_executable(scree_tests
  SceneTest.cpp
  ObjImportTest.cpp
  MeshImportTest.cpp
  BakeTest.cpp
  SubdivisionTest.cpp
  CoreTest.cpp
  AtomicSaveTest.cpp
  TerrainTest.cpp
  ScatterTest.cpp
  PresetTest.cpp
  OutputTest.cpp
  PropertyTest.cpp
  EditTest.cpp
  WorldTest.cpp
  AssetsTest.cpp
  AnimTest.cpp
  TimelineEditTest.cpp
  RoundTripTest.cpp
  ExportTest.cpp)
target_link_libraries(scree_tests PRIVATE scree_engine scree_test_main TBB::tbb nlohmann_json::nlohmann_json)
add_executable(scree_save_helper save_helper.cpp)
target_link_libraries(scree_save_helper PRIVATE scree_engine)
add_dependencies(scree_tests scree_save_helper)
target_compile_definitions(scree_tests PRIVATE
  SCREE_SAVE_HELPER="$<TARGET_FILE:scree_save_helper>"
  SCREE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SCREE_CONTENT_DIR="${SCREE_CONTENT_DIR}")
gtest_discover_tests(scree_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SAN_ENV}")

add_executable(scree_gl_tests RenderGLTest.cpp LodGLTest.cpp CullGLTest.cpp DepositGLTest.cpp GoldenGLTest.cpp LiveGLTest.cpp AnimGLTest.cpp InstanceLayoutGLTest.cpp GoldenImage.cpp)
target_link_libraries(scree_gl_tests PRIVATE scree_engine scree_test_main Scree::OpenImageIO)
target_compile_definitions(scree_gl_tests PRIVATE
  SCREE_CONTENT_DIR="${SCREE_CONTENT_DIR}"
  SCREE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SCREE_SHADER_SOURCE_DIR="${SCREE_SHADER_DIR}")
add_dependencies(scree_gl_tests content)
# Under the sanitizers, processes that load the GL driver run without LeakSanitizer: Mesa's
# llvmpipe keeps allocations at exit, and without frame pointers in the driver their stacks
# cannot be unwound to match a suppression. ASan and UBSan stay on; every process that does not
# load GL (unit tests, the bad-input corpus) keeps leak detection.
set(GL_ENV "")
if(SCREE_SANITIZE)
  set(GL_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
gtest_discover_tests(scree_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl ENVIRONMENT "${GL_ENV}")

# Looks at the images the command-line tests write (goldens, plausibility, encodings).
add_executable(scree_image_check image_check.cpp GoldenImage.cpp)
target_link_libraries(scree_image_check PRIVATE scree_engine)
target_compile_definitions(scree_image_check PRIVATE SCREE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

# The layering is a build error: a probe that includes render/ from scene/ must fail to compile.
add_library(scree_layering_probe STATIC EXCLUDE_FROM_ALL layering_probe.cpp)
target_link_libraries(scree_layering_probe PRIVATE scree_scene)
add_test(NAME layering COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})

# The window context needs a display: Xvfb, through xvfb-run (tools/setup.sh installs it).
add_executable(scree_window_test WindowTest.cpp)
target_link_libraries(scree_window_test PRIVATE scree_engine scree_test_main)
target_compile_definitions(scree_window_test PRIVATE SCREE_CONTENT_DIR="${SCREE_CONTENT_DIR}")
add_dependencies(scree_window_test content)
add_test(NAME window_context COMMAND xvfb-run -a -s "-screen 0 640x480x24" $<TARGET_FILE:scree_window_test>)
set_tests_properties(window_context PROPERTIES LABELS gl ENVIRONMENT "${GL_ENV}")

# COST (the seconds a run takes under the sanitizers) starts the long tests first in a fresh
# build, which has no timing history yet, so the last minutes do not run on one core.
add_test(NAME cli_render COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_render_test.sh
  $<TARGET_FILE:scree-render> ${SCREE_CONTENT_DIR}/scenes/default.json ${CMAKE_CURRENT_BINARY_DIR}/cli $<TARGET_FILE:scree_image_check>)
set_tests_properties(cli_render PROPERTIES LABELS cli COST 170 ENVIRONMENT "${GL_ENV}")

add_test(NAME cli_sequence COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_sequence_test.sh
  $<TARGET_FILE:scree-render> ${SCREE_CONTENT_DIR}/scenes/default.json ${CMAKE_CURRENT_BINARY_DIR}/cli_sequence)
set_tests_properties(cli_sequence PROPERTIES LABELS cli COST 150 ENVIRONMENT "${GL_ENV}")

add_test(NAME cli_asset COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_asset_test.sh
  $<TARGET_FILE:scree-asset> $<TARGET_FILE:scree-bake> ${Python3_EXECUTABLE} ${SCREE_CONTENT_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_asset)
set_tests_properties(cli_asset PROPERTIES LABELS cli COST 30)
add_test(NAME cli_terrain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_terrain_test.sh
  $<TARGET_FILE:scree-terrain> $<TARGET_FILE:scree-render> ${Python3_EXECUTABLE} ${SCREE_CONTENT_DIR}/scenes/default.json ${CMAKE_CURRENT_BINARY_DIR}/cli_terrain
  $<TARGET_FILE:scree_image_check>)
set_tests_properties(cli_terrain PROPERTIES LABELS cli COST 40 ENVIRONMENT "${GL_ENV}")

add_executable(scree_layout_dump layout_dump.cpp)
target_link_libraries(scree_layout_dump PRIVATE scree_engine TBB::tbb)
add_test(NAME determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh
  $<TARGET_FILE:scree-render> $<TARGET_FILE:scree_layout_dump> ${SCREE_CONTENT_DIR}/scenes/default.json
  ${CMAKE_CURRENT_BINARY_DIR}/determinism)
set_tests_properties(determinism PROPERTIES LABELS cli COST 70 ENVIRONMENT "${GL_ENV}")

# The bad-input corpus: generated into the build tree, every file fed through scree-render.
add_test(NAME bad_input_corpus COMMAND sh -c "\"${Python3_EXECUTABLE}\" \"${CMAKE_CURRENT_SOURCE_DIR}/corpus/generate.py\" \"${CMAKE_CURRENT_BINARY_DIR}/corpus\" \"${SCREE_CONTENT_DIR}\" && \"${Python3_EXECUTABLE}\" \"${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.py\" \"$<TARGET_FILE:scree-render>\" \"${CMAKE_CURRENT_BINARY_DIR}/corpus\"")
set_tests_properties(bad_input_corpus PROPERTIES LABELS cli TIMEOUT 900 COST 180 ENVIRONMENT "${SAN_ENV}")

# The editor's logic, without a window (the engine-only build, CI's sanitizer copy, has no editor/).
if(TARGET scree_editor_core)
  add_executable(scree_editor_tests EditorTest.cpp CommandTest.cpp FirstHourTest.cpp)
  target_link_libraries(scree_editor_tests PRIVATE scree_editor_core scree_engine scree_test_main)
  target_compile_definitions(scree_editor_tests PRIVATE SCREE_CONTENT_DIR="${SCREE_CONTENT_DIR}")
  add_dependencies(scree_editor_tests content)
  gtest_discover_tests(scree_editor_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SAN_ENV}")
endif()
if(TARGET scree-editor)
  # The editor scripted under Xvfb (tools/setup.sh installs it): a session and a crash.
  add_test(NAME editor_script COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editor_test.sh
    $<TARGET_FILE:scree-editor> $<TARGET_FILE:scree-render> $<TARGET_FILE:scree_image_check> ${SCREE_CONTENT_DIR}/scenes/default.json
    ${CMAKE_CURRENT_BINARY_DIR}/editor)
  set_tests_properties(editor_script PROPERTIES LABELS "gl;editor" TIMEOUT 900 COST 1000 ENVIRONMENT "${GL_ENV}")  # long: start it first
  # The authoring tools scripted: brush, presets, timeline playback against scree-render, repetition.
  add_test(NAME editor_authoring COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/editor_authoring_test.sh
    $<TARGET_FILE:scree-editor> $<TARGET_FILE:scree-render> $<TARGET_FILE:scree_image_check> ${SCREE_CONTENT_DIR}/scenes/default.json
    ${CMAKE_CURRENT_BINARY_DIR}/editor_authoring)
  set_tests_properties(editor_authoring PROPERTIES LABELS "gl;editor" TIMEOUT 900 COST 900 ENVIRONMENT "${GL_ENV}")
  # The editor's first hour (tests/xinput/first_hour.py): real X input (xdotool) on an Xvfb
  # display, what the window shows read back from --probe. One test per finding.
  foreach(t gizmo_click_is_no_edit inspector_and_key_button_at_the_playhead keys_in_text_fields_survive_slow_frames open_uses_the_typed_path
            resizing_keeps_the_layout_and_redraws status_and_messages saving_rewrites_no_number every_input_answers_at_once
            names_a_designer_reads small_ones undo_cannot_be_fooled import_a_mesh_by_hand export_by_hand)
    add_test(NAME xinput_${t} COMMAND xvfb-run -a -s "-screen 0 1600x900x24" ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/xinput/first_hour.py
      $<TARGET_FILE:scree-editor> ${SCREE_CONTENT_DIR} ${CMAKE_CURRENT_BINARY_DIR}/xinput/${t} ${t})
    set_tests_properties(xinput_${t} PROPERTIES LABELS "gl;editor;xinput" TIMEOUT 600 COST 300 ENVIRONMENT "${GL_ENV}")
  endforeach()
endif()

# The level export, checked by the Khronos glTF Validator (npm), assimp and our own check.
add_test(NAME cli_export COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_export_test.sh
  $<TARGET_FILE:scree-export> ${SCREE_CONTENT_DIR}/scenes/default.json node ${CMAKE_SOURCE_DIR}/tools/web ${Python3_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/cli_export)
set_tests_properties(cli_export PROPERTIES LABELS cli COST 40)

# The level as a web page, in headless Chromium (WebGL 2 on SwiftShader): no console error, and its
# masks view agrees with scree-render's on >= 97 % of pixels.
add_test(NAME web_page COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web_page_test.sh
  $<TARGET_FILE:scree-export> $<TARGET_FILE:scree-render> ${SCREE_CONTENT_DIR}/scenes/default.json ${CMAKE_CURRENT_BINARY_DIR}/web_page)
# Chromium's CPU renderer takes both cores: alone, so the timing-sensitive tests (xinput) never share them with it.
set_tests_properties(web_page PROPERTIES LABELS "cli;gl" COST 40 PROCESSORS 2 ENVIRONMENT "${GL_ENV}")
