// The GPU reference as a render worker's backend (render_worker.h): its own headless GL
// context (gl/headless_context.h, EGL surfaceless) on the worker's thread, so that an
// llvmpipe frame and its readback no longer hold the UI loop. The window's context only
// draws the interface.
#pragma once

#include "render_worker.h"

#include <memory>

namespace rlab::ui {

// Creates the context and the renderer on the calling thread (the worker's). When either
// fails, every render returns "GPU reference unavailable: <why>".
std::unique_ptr<RenderBackend> make_gpu_backend();

}  // namespace rlab::ui
