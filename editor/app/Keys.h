// GLFW's key codes (io.KeysDown indices of ImGui's GLFW backend), without GLFW's header: GLFW
// stays inside engine/render (the layering test).
#pragma once

namespace scree::editor::key {
constexpr int Space = 32, A = 65, D = 68, E = 69, F = 70, N = 78, O = 79, Q = 81, R = 82, S = 83, W = 87, Y = 89, Z = 90;
constexpr int Escape = 256, Enter = 257, Delete = 261, Home = 268, End = 269, F2 = 291, F12 = 301;
constexpr int LeftBracket = 91, RightBracket = 93, B = 66, G = 71, K = 75, L = 76, X = 88, I = 73;
constexpr int Right = 262, Left = 263, Down = 264, Up = 265;
// A key name in a script ("W", "Delete", "F12", "Home") to its code; -1 when unknown.
int fromName(const std::string& name);
}  // namespace scree::editor::key
