# app: the renderlab executable: command-line subcommands, the GPU reference renderer
# (OpenGL 3.3 core, also headless through EGL surfaceless) and the GLFW + Dear ImGui window.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_subdirectory(gl)
file(GLOB_RECURSE RLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER RLAB_APP_SOURCES EXCLUDE REGEX "/gl/")
add_executable(renderlab ${RLAB_APP_SOURCES})
target_include_directories(renderlab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# GL entry points come straight from libOpenGL (glvnd exports the 4.5 core API).
target_compile_definitions(renderlab PRIVATE GL_GLEXT_PROTOTYPES RLAB_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(renderlab PRIVATE rlab_core rlab_gl rlab_lab_tests rlab_lab_impls nlohmann_json::nlohmann_json
  glfw PkgConfig::IMGUI ${STB_LINK_LIBRARIES} OpenGL::OpenGL OpenGL::EGL)

# Optional: Embree 3 in `renderlab bench raycast` (Debian libembree-dev); never needed to build or test.
if(RLAB_WITH_EMBREE)
  find_package(embree 3 REQUIRED)
  target_link_libraries(renderlab PRIVATE embree)
  target_compile_definitions(renderlab PRIVATE RLAB_HAVE_EMBREE)
endif()

# Optional: meshoptimizer's meshopt_simplify in `renderlab bench lod` (Debian libmeshoptimizer-dev).
if(RLAB_WITH_MESHOPTIMIZER)
  find_package(meshoptimizer REQUIRED)
  target_link_libraries(renderlab PRIVATE meshoptimizer::meshoptimizer)
  target_compile_definitions(renderlab PRIVATE RLAB_HAVE_MESHOPTIMIZER)
endif()
