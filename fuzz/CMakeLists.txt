# fuzz/: libFuzzer harnesses for every reader of untrusted input. Each fuzz_*.cpp defines
# LLVMFuzzerTestOneInput. Two builds use them:
#  - RLAB_FUZZ=ON (clang only; scripts/fuzz.sh configures build-fuzz/): fuzz_TARGET, linked
#    with libFuzzer's main, ASan and UBSan, with stb_image, tinygltf and tinyobjloader
#    compiled from their headers (instrumented_*.cpp) so that the fuzzer sees their branches.
#  - the default build with tests: fuzz_replay_TARGET, the same harness and replay_main.cpp,
#    which runs it once per file; tests/CMakeLists.txt replays the corpora and the
#    regression inputs with it (seconds, no clang).
set(RLAB_FUZZ_TARGETS obj gltf glb image camera cli panorama trace)

# The CLI flags and render.json's camera block live in app/cli; compiled again here so
# that the harnesses need neither GLFW nor OpenGL.
add_library(rlab_fuzz_cli STATIC ${PROJECT_SOURCE_DIR}/app/cli/options.cpp
                                 ${PROJECT_SOURCE_DIR}/app/cli/render_json.cpp)
target_include_directories(rlab_fuzz_cli PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(rlab_fuzz_cli PUBLIC rlab_core nlohmann_json::nlohmann_json)

if(RLAB_FUZZ)
  add_library(rlab_fuzz_thirdparty OBJECT instrumented_stb.cpp instrumented_parsers.cpp)
  target_link_libraries(rlab_fuzz_thirdparty PRIVATE rlab_warnings TinyGLTF::TinyGLTF
                        tinyobjloader::tinyobjloader PkgConfig::STB nlohmann_json::nlohmann_json)
endif()

# rlab_fuzz_target(TARGET SOURCE [DEFINE]) -> fuzz_TARGET and/or fuzz_replay_TARGET
function(rlab_fuzz_target name source)
  set(define ${ARGN})
  set(libs rlab_core rlab_fuzz_cli TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader PkgConfig::STB)
  if(RLAB_FUZZ)
    add_executable(fuzz_${name} ${source} $<TARGET_OBJECTS:rlab_fuzz_thirdparty>)
    target_link_libraries(fuzz_${name} PRIVATE ${libs})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(fuzz_${name} PRIVATE ${define})
  endif()
  if(RLAB_BUILD_TESTS)
    add_executable(fuzz_replay_${name} ${source} replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${libs})
    target_compile_definitions(fuzz_replay_${name} PRIVATE ${define})
  endif()
endfunction()

rlab_fuzz_target(obj fuzz_scene.cpp RLAB_FUZZ_NAME="input.obj")
rlab_fuzz_target(gltf fuzz_scene.cpp RLAB_FUZZ_NAME="input.gltf")
rlab_fuzz_target(glb fuzz_scene.cpp RLAB_FUZZ_NAME="input.glb")
rlab_fuzz_target(image fuzz_image.cpp)
rlab_fuzz_target(camera fuzz_camera.cpp)
rlab_fuzz_target(cli fuzz_cli.cpp)
rlab_fuzz_target(panorama fuzz_panorama.cpp)
rlab_fuzz_target(trace fuzz_trace.cpp)
