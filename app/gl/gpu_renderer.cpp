// Placeholder, replaced by the GPU reference renderer.
namespace rlab::gl {}
