cmake_minimum_required(VERSION 3.22)
project(renderlab VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(RLAB_BUILD_APP "Build the renderlab executable (needs GLFW, Dear ImGui, EGL/GL)" ON)
option(RLAB_BUILD_TESTS "Build the doctest suites" ON)
option(RLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RLAB_SIMD_CLONES "Compile the vectorised loops for AVX2 too, picked at run time (core/rlab/base/simd_dispatch.h)" ON)
option(RLAB_WITH_EMBREE "Build the Embree comparison into renderlab bench (optional)" OFF)
option(RLAB_WITH_MESHOPTIMIZER "Build the meshoptimizer comparison into renderlab bench lod (optional)" OFF)
option(RLAB_FUZZ "Build the libFuzzer harnesses fuzz/fuzz_* (clang only; scripts/fuzz.sh configures build-fuzz/)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(rlab_warnings INTERFACE)
target_compile_options(rlab_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(RLAB_SANITIZE)
  target_compile_options(rlab_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(rlab_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(RLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RLAB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++, or run scripts/fuzz.sh")
  endif()
  # Coverage for the fuzzer in every object; libFuzzer's main only in fuzz/'s executables.
  target_compile_options(rlab_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenMP REQUIRED)
find_package(doctest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(JPEG REQUIRED)  # libjpeg-turbo: JPEG files (core/rlab/image/jpeg_decode.h)

add_subdirectory(core)
add_subdirectory(labs)
if(RLAB_BUILD_APP)
  add_subdirectory(app)
endif()
# The students' hand-out (scripts/make-handout.sh) has no tests/: it grades with renderlab grade.
# The fuzz harnesses (fuzz/CMakeLists.txt): libFuzzer executables with RLAB_FUZZ, replay
# executables for tests/ otherwise (the hand-out, which has no tests/, builds neither).
if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt AND
   (RLAB_FUZZ OR (RLAB_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)))
  add_subdirectory(fuzz)
endif()
if(RLAB_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  enable_testing()
  add_subdirectory(tests)
endif()
