file(GLOB RLAB_APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${RLAB_APP_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rlab_test_main rlab_gl)
  add_dependencies(${name} renderlab)
  rlab_add_suite(${name} app)
endforeach()

# The window's non-GUI helpers (no ImGui, no GL) are compiled into their unit test.
target_sources(test_sample_view PRIVATE ${PROJECT_SOURCE_DIR}/app/ui/sample_view.cpp
                                        ${PROJECT_SOURCE_DIR}/app/ui/reference_error.cpp)
target_include_directories(test_sample_view PRIVATE ${PROJECT_SOURCE_DIR}/app/ui)
