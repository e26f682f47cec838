# The editor: a library of its logic (document, history, selection, tools, camera, preferences,
# scripts; no window, tested by tests/EditorTest.cpp) and the application (GLFW + Dear ImGui).
add_library(scree_editor_core STATIC core/Document.cpp core/Prefs.cpp core/Selection.cpp core/Tools.cpp core/CameraNav.cpp
  core/Inspect.cpp core/Script.cpp core/Brush.cpp core/TimelineEdit.cpp core/Repetition.cpp core/PresetOps.cpp)
target_include_directories(scree_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scree_editor_core PUBLIC scree_world PRIVATE nlohmann_json::nlohmann_json)

add_executable(scree-editor app/main.cpp app/App.cpp app/Panels.cpp app/Viewport.cpp app/ScriptRun.cpp app/FileBrowser.cpp app/Theme.cpp app/Brushes.cpp app/TimelinePanel.cpp app/PresetPanel.cpp app/Overlay.cpp)
target_link_libraries(scree-editor PRIVATE scree_editor_core scree_engine PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
target_compile_definitions(scree-editor PRIVATE
  SCREE_DEFAULT_SCENE="${SCREE_CONTENT_DIR}/scenes/default.json"
  SCREE_UI_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
add_dependencies(scree-editor content)
