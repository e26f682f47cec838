cmake_minimum_required(VERSION 3.25)
project(Scree VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SCREE_BUILD_TESTS "Build the test suite" ON)
option(SCREE_BUILD_EDITOR "Build the interactive editor (needs GLFW + Dear ImGui)" ON)
option(SCREE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SCREE_FUZZ "Build only the libFuzzer targets (needs clang-14)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)
if(SCREE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

# Where the engine finds its GLSL sources and the bundled content when run from the build tree.
set(SCREE_SHADER_DIR ${CMAKE_SOURCE_DIR}/shaders)
set(SCREE_CONTENT_DIR ${CMAKE_SOURCE_DIR}/content)

if(SCREE_FUZZ)
  set(SCREE_BUILD_TESTS OFF)
  set(SCREE_BUILD_EDITOR OFF)
  include(ScreeDependencies)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(ScreeDependencies)
add_subdirectory(engine)
add_subdirectory(tools)
# The engine builds and tests without the editor (CI builds a copy with editor/ deleted).
if(SCREE_BUILD_EDITOR AND EXISTS ${CMAKE_SOURCE_DIR}/editor/CMakeLists.txt)
  add_subdirectory(editor)
endif()
if(SCREE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
