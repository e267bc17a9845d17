find_package(doctest REQUIRED)
include(doctest)  # doctest_discover_tests: one ctest test per doctest case

# Registers every case of a suite executable as its own ctest test, so ctest's summary counts
# cases, and a case that calls rlab::test::skip() (its process exits 77) shows as skipped.
function(rlab_add_suite target label)
  doctest_discover_tests(${target} TEST_PREFIX "${target}: " EXTRA_ARGS --no-intro
    PROPERTIES LABELS ${label} SKIP_RETURN_CODE 77 TIMEOUT 900)
endfunction()

# One doctest executable per suite file (tests/test_<module>.cpp), all run by ctest.
add_library(rlab_test_main STATIC test_main.cpp)
target_link_libraries(rlab_test_main PUBLIC doctest::doctest rlab_core)
target_compile_definitions(rlab_test_main PUBLIC
  RLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RLAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  $<$<BOOL:${RLAB_SANITIZE}>:RLAB_SANITIZER_BUILD>)

file(GLOB RLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM RLAB_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
foreach(src ${RLAB_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rlab_test_main)
  rlab_add_suite(${name} core)
endforeach()

# The fuzz harnesses (fuzz/) replayed over their seed corpora and the inputs of past
# findings (tests/data/fuzz/TARGET): each input once through LLVMFuzzerTestOneInput, built
# by GCC without libFuzzer (CI replays, it does not fuzz; scripts/fuzz.sh fuzzes). In an
# empty working folder, so the relative resources an input names are never found.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz-replay)
foreach(t obj gltf glb image camera cli panorama trace)
  if(TARGET fuzz_replay_${t})
    set(inputs ${PROJECT_SOURCE_DIR}/fuzz/corpus/${t})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz/${t})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz/${t})
    endif()
    add_test(NAME "fuzz replay: ${t}" COMMAND fuzz_replay_${t} ${inputs}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz-replay)
    set_tests_properties("fuzz replay: ${t}" PROPERTIES LABELS core TIMEOUT 300)
  endif()
endforeach()

# The labs: test_lab_paths checks the readable paths with the reference implementations;
# test_labs runs the grader, renderlab-grade.
target_link_libraries(test_lab_paths PRIVATE rlab_lab_impls)
target_link_libraries(test_labs PRIVATE nlohmann_json::nlohmann_json)
# test_jpeg_decode compares libjpeg-turbo with stb_image and encodes CMYK with libjpeg.
target_link_libraries(test_jpeg_decode PRIVATE PkgConfig::STB JPEG::JPEG)
add_dependencies(test_labs renderlab-grade)

# The hand-out and the Gradescope autograder, built and graded as a teacher would (Release
# build only: each builds the project once more).
if(NOT RLAB_SANITIZE)
  add_test(NAME "labs: the hand-out builds, its skeleton scores 0, the pasted reference full marks"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_handout.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/check-handout)
  add_test(NAME "labs: the autograder on a simulated Gradescope tree gives the grader's scores"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/labs/check_autograder.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/check-autograder)
  set_tests_properties("labs: the hand-out builds, its skeleton scores 0, the pasted reference full marks"
                       "labs: the autograder on a simulated Gradescope tree gives the grader's scores"
                       PROPERTIES LABELS labs TIMEOUT 1800 RUN_SERIAL TRUE)
endif()

# Tests that run the renderlab executable (CLI, GPU, app) live in tests/app/.
if(RLAB_BUILD_APP)
  add_subdirectory(app)
endif()
