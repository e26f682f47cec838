# The editor: a library of its logic (the session, commands, keymap, document, history, selection,
# tools, gizmo, camera, preferences, scripts; no window, tested by tests/EditorTest.cpp and
# tests/CommandTest.cpp) and the application (GLFW + Dear ImGui), which draws the panels.
add_library(scree_editor_core STATIC
  core/Document.cpp core/Prefs.cpp core/Selection.cpp core/Tools.cpp core/CameraNav.cpp core/Inspect.cpp core/Script.cpp core/Brush.cpp
  core/TimelineEdit.cpp core/Repetition.cpp core/PresetOps.cpp core/Session.cpp core/Keymap.cpp core/Commands.cpp core/CommandsFile.cpp
  core/CommandsView.cpp core/CommandsTimeline.cpp core/Menus.cpp core/ScriptVerbs.cpp core/Gizmo.cpp core/InputQueue.cpp core/AssetImport.cpp core/SessionAssets.cpp)
target_include_directories(scree_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(scree_editor_core PUBLIC scree_world scree_bake scree_export PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(scree_editor_core PRIVATE SCREE_DEFAULT_SCENE="${SCREE_CONTENT_DIR}/scenes/default.json")

add_executable(scree-editor app/main.cpp app/App.cpp app/Ui.cpp app/Dialogs.cpp app/FileBrowser.cpp app/Theme.cpp
  app/ViewportPanel.cpp app/ViewportBrush.cpp app/ViewportOverlay.cpp app/InspectorPanel.cpp app/OutlinerPanel.cpp app/PresetPanel.cpp app/AssetPanel.cpp
  app/TimelinePanel.cpp app/TimelineCurves.cpp app/BottomPanels.cpp
  app/ScriptRunner.cpp app/ScriptInput.cpp app/ScriptChecks.cpp app/ScriptMeasure.cpp app/Probe.cpp app/AppProbe.cpp)
target_link_libraries(scree-editor PRIVATE scree_editor_core scree_engine PkgConfig::IMGUI glfw nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(scree-editor PRIVATE
  SCREE_DEFAULT_SCENE="${SCREE_CONTENT_DIR}/scenes/default.json"
  SCREE_UI_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
add_dependencies(scree-editor content)
