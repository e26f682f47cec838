// The editor's look: a dark theme with one accent, DejaVu Sans (Debian's fonts-dejavu-core, which
// the setup script installs) at 15 px times the UI scale, instead of ImGui's tiny bitmap font.
#pragma once
#include <imgui.h>

namespace scree::editor {

void applyTheme(float scale);
// Loads the UI font (and a larger one for headings); null when the font file is missing.
ImFont* loadFonts(float scale, ImFont** big);

// The accent (selection, active handles) and the gizmo's axis colours.
constexpr ImU32 kAccent = IM_COL32(255, 160, 40, 255);
constexpr ImU32 kAxisX = IM_COL32(230, 70, 70, 255), kAxisY = IM_COL32(110, 200, 70, 255), kAxisZ = IM_COL32(70, 130, 240, 255);

}  // namespace scree::editor
