#include "key_queue.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>

namespace rlab::ui {

void KeyQueue::on_key_event(int key, int scancode, int action, int mods) {
  auto seen = std::find(pressed_this_frame_.begin(), pressed_this_frame_.end(), key);
  if (action == GLFW_RELEASE && seen != pressed_this_frame_.end()) {
    deferred_releases_.push_back({key, scancode, mods});
    return;
  }
  ImGui_ImplGlfw_KeyCallback(window_, key, scancode, action, mods);
  if (action == GLFW_PRESS) pressed_this_frame_.push_back(key);
  if (action == GLFW_PRESS || action == GLFW_REPEAT) presses_.push_back({key, mods});
}

void KeyQueue::before_new_frame() {
  for (const KeyRelease& r : ready_releases_)
    ImGui_ImplGlfw_KeyCallback(window_, r.key, r.scancode, GLFW_RELEASE, r.mods);
  ready_releases_.clear();
}

void KeyQueue::after_new_frame() {
  pressed_this_frame_.clear();
  ready_releases_.swap(deferred_releases_);
}

std::vector<KeyPress> KeyQueue::take_presses() {
  std::vector<KeyPress> presses;
  presses.swap(presses_);
  return presses;
}

}  // namespace rlab::ui
