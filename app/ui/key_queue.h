// The window's key events, between GLFW and Dear ImGui 1.86, which polls key state once
// per frame: a press and its release arriving within one frame (xdotool, a fast tap on a
// slow frame) would be lost, so such a release is held back and handed to ImGui just
// before the following NewFrame() (never mid-frame: ImGui asserts that modifier state
// stays put within a frame), and presses (and repeats) are queued for the app's shortcuts.
#pragma once

#include <vector>

struct GLFWwindow;

namespace rlab::ui {

struct KeyPress {
  int key, mods;
};

class KeyQueue {
 public:
  explicit KeyQueue(GLFWwindow* window) : window_(window) {}
  void on_key_event(int key, int scancode, int action, int mods);  // every GLFW key event
  void before_new_frame();                                         // the held-back releases
  void after_new_frame();
  std::vector<KeyPress> take_presses();  // since the last call

 private:
  struct KeyRelease {
    int key, scancode, mods;
  };
  GLFWwindow* window_;
  std::vector<KeyPress> presses_;
  std::vector<int> pressed_this_frame_;
  std::vector<KeyRelease> deferred_releases_;  // from this frame's events
  std::vector<KeyRelease> ready_releases_;     // their press has been seen by NewFrame()
};

}  // namespace rlab::ui
