// run_app: the window, the GL 3.3+ core context and Dear ImGui around LabApp.
#include "app.h"

#include "lab_app.h"
#include "latest_job.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rlab::ui {

namespace {

std::string g_glfw_error;  // the last GLFW error, for the one-line message

void on_glfw_error(int, const char* description) { g_glfw_error = description ? description : "?"; }

void on_drop(GLFWwindow* window, int count, const char** paths) {
  if (auto* app = static_cast<LabApp*>(glfwGetWindowUserPointer(window))) app->on_drop(count, paths);
}

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
  if (auto* app = static_cast<LabApp*>(glfwGetWindowUserPointer(window)))
    app->on_key_event(key, scancode, action, mods);
  else
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
}

int no_display(const std::string& why) {
  std::fprintf(stderr,
               "renderlab: no display (%s): the lab window cannot open; render headless with "
               "`renderlab render --scene NAME --out DIR` instead\n",
               why.c_str());
  return 1;
}

}  // namespace

int run_app(const AppLaunch& launch) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) return no_display("DISPLAY is not set");
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) return no_display("GLFW could not connect: " + g_glfw_error);

  // 3.3 core at least; Mesa hands out its newest core version (4.5 on llvmpipe), which the
  // GPU reference uses for glClipControl.
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(1600, 900, "renderlab", nullptr, nullptr);
  if (!window) {
    std::string why = "no OpenGL 3.3 core window: " + g_glfw_error;
    glfwTerminate();
    return no_display(why);
  }
  glfwMakeContextCurrent(window);
  // No vsync: the frame loop's own rate is what the stats show (and what Xvfb measures).
  glfwSwapInterval(0);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // a fixed layout, the same on every start
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int code = 0;
  {
    LabApp app(window, launch);
    glfwSetWindowUserPointer(window, &app);
    glfwSetDropCallback(window, on_drop);
    glfwSetKeyCallback(window, on_key);  // replaces ImGui's, which on_key calls first
    if (Status st = app.init(); !st) {
      std::fprintf(stderr, "renderlab: error: %s\n", st.error().c_str());
      code = 1;
    } else {
      code = app.run();
    }
    if (jobs_in_flight() > 0) {
      // A render is still running (the window was closed, or the scripted quit stopped
      // waiting): core cannot interrupt it and LabApp's workers would join it, for minutes
      // on a brute-force ray cast of a large scene. Everything the app writes (screenshot,
      // summary, exports) is written by now, so the process ends here.
      std::fflush(nullptr);
      std::_Exit(code);
    }
    glfwSetDropCallback(window, nullptr);
    glfwSetKeyCallback(window, ImGui_ImplGlfw_KeyCallback);
    glfwSetWindowUserPointer(window, nullptr);
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace rlab::ui
