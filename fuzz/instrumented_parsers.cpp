// Fuzz build only: tinygltf's and tinyobjloader's implementations compiled here, from
// Debian's headers, with the fuzzer's coverage and the sanitizers, in place of
// libtinygltf.so and libtinyobjloader.so (which take no part in the search otherwise).
// tinygltf's image decoding stays stb_image's (instrumented_stb.cpp).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
