# rlab_gl: the GPU reference renderer (OpenGL 4.5 core, falling back to 3.3 core) and its
# headless EGL surfaceless context. Linked by the renderlab executable and tests/app.
file(GLOB RLAB_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rlab_gl STATIC ${RLAB_GL_SOURCES})
target_include_directories(rlab_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# GL entry points come straight from libOpenGL (glvnd exports the 4.5 core API): no loader.
target_compile_definitions(rlab_gl PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(rlab_gl PUBLIC rlab_core OpenGL::OpenGL OpenGL::EGL)
