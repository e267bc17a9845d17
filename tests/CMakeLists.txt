find_package(doctest REQUIRED)

# One doctest executable per suite file (tests/test_<module>.cpp), all run by ctest.
add_library(rlab_test_main STATIC test_main.cpp)
target_link_libraries(rlab_test_main PUBLIC doctest::doctest rlab_core)
target_compile_definitions(rlab_test_main PUBLIC
  RLAB_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models"
  RLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RLAB_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

file(GLOB RLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM RLAB_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
foreach(src ${RLAB_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rlab_test_main)
  add_test(NAME ${name} COMMAND ${name} --no-intro)
  set_tests_properties(${name} PROPERTIES LABELS "core" TIMEOUT 900)
endforeach()

# Tests that run the renderlab executable (CLI, GPU, app) live in tests/app/.
if(RLAB_BUILD_APP)
  add_subdirectory(app)
endif()
