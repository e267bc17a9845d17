// Fuzz build only: stb_image's implementation compiled here, from Debian's header, with the
// fuzzer's coverage and the sanitizers (Debian's libstb.so is neither). The executable's
// definitions take precedence over the shared library's.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
