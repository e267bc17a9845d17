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

# The render worker (app/ui/render_worker.cpp: core's render() off the UI thread, the labs'
# readable paths, the photosphere) with core and the labs, no window.
target_sources(test_render_worker PRIVATE ${PROJECT_SOURCE_DIR}/app/ui/render_worker.cpp)
target_include_directories(test_render_worker PRIVATE ${PROJECT_SOURCE_DIR}/app/ui)
target_link_libraries(test_render_worker PRIVATE rlab_lab_impls)
