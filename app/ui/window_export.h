// The window's exports: a PNG of the whole window (F12, --screenshot) and the
// `renderlab render` command line of the current view (Ctrl+C): the camera written to
// renderlab-camera.json in the save folder, the command on the clipboard and kept for
// the controls' text box.
#pragma once

#include "app_state.h"

#include <string>

struct GLFWwindow;

namespace rlab::ui {

class WindowExport {
 public:
  WindowExport(GLFWwindow* window, AppState& state) : window_(window), state_(state) {}
  // Reads the back buffer (what the last draw call rendered); the status line says how it went.
  bool write_window_png(const std::string& path);
  void copy_command_line();
  std::string& command_line() { return command_line_; }  // empty until the first copy

 private:
  GLFWwindow* window_;
  AppState& state_;
  std::string command_line_;
};

}  // namespace rlab::ui
