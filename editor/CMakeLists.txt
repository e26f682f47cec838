# The interactive editor arrives with its own issue; for now the target only proves that the
# editor's dependencies (GLFW, Dear ImGui) resolve and that it links against the engine.
add_executable(scree-editor main.cpp)
target_link_libraries(scree-editor PRIVATE scree_engine glfw PkgConfig::IMGUI)
