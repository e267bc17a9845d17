#include "window_export.h"

#include "cli/options.h"
#include "cli/render_json.h"
#include "gl/gl_api.h"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace rlab::ui {

bool WindowExport::write_window_png(const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  std::vector<uint8_t> rows(size_t(w) * size_t(h) * 3), flipped(rows.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  const size_t stride = size_t(w) * 3;
  for (int y = 0; y < h; ++y)  // GL's row 0 is the bottom; PNG's is the top
    std::memcpy(&flipped[size_t(y) * stride], &rows[size_t(h - 1 - y) * stride], stride);
  Status st = write_png_rgb8(path, w, h, flipped);
  if (!st) {
    std::fprintf(stderr, "renderlab: %s\n", st.error().c_str());
    state_.set_status(st.error(), true);
    return false;
  }
  state_.set_status("saved the window to " + path);
  return true;
}

void WindowExport::copy_command_line() {
  namespace fs = std::filesystem;
  // The camera to renderlab-camera.json in the save folder.
  fs::path dir = state_.save_dir.empty() ? fs::path(".") : fs::path(state_.save_dir);
  std::string camera_file = fs::absolute(dir / "renderlab-camera.json").lexically_normal().string();
  RenderSettings s = state_.slot_settings(state_.slots[0]);
  nlohmann::json j;
  j["camera"] = cli::camera_json(state_.camera, s);
  std::string text = j.dump(2) + "\n";
  Status st = write_file_atomic(camera_file, text.data(), text.size());
  // The command that renders view A's frame, on the clipboard and stdout.
  std::string scene = state_.scene_name;
  if (fs::exists(scene)) scene = fs::absolute(scene).lexically_normal().string();
  command_line_ = cli::command_line(scene, s, st ? camera_file : "");
  if (!st) command_line_ += "   # camera not saved: " + st.error();
  if (state_.lights_edited) command_line_ += "   # note: the edited lights are not reproduced";
  glfwSetClipboardString(window_, command_line_.c_str());
  std::printf("renderlab app: copied: %s\n", command_line_.c_str());
  std::fflush(stdout);
  state_.set_status("copied the command line to the clipboard (camera in " + camera_file + ")");
}

}  // namespace rlab::ui
