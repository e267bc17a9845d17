// What the window's panels share on screen: the columns' widths and the text colours.
#pragma once

#include <imgui.h>

#include <cstdint>

namespace rlab::ui {

// The controls column on the left and the inspector-and-stats column on the right, in
// pixels before the UI scale; the views fill the middle.
inline constexpr float kControlsWidth = 370.0f;
inline constexpr float kSideWidth = 380.0f;

inline const ImVec4 kDimColor{0.65f, 0.65f, 0.65f, 1.0f};
inline const ImVec4 kErrorColor{1.0f, 0.35f, 0.35f, 1.0f};
inline const ImVec4 kWarningColor{1.0f, 0.8f, 0.3f, 1.0f};

// ImGui's handle of an OpenGL texture name.
inline ImTextureID tex_id(unsigned gl_name) { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(gl_name)); }

}  // namespace rlab::ui
