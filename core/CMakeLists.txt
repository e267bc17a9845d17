# core: plain C++ with GLM. No OpenGL, GLFW or ImGui here.
file(GLOB_RECURSE RLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Development aid: leave out sources matching a regex (e.g. a module someone is mid-edit on).
set(RLAB_CORE_EXCLUDE "" CACHE STRING "regex of core sources to leave out of the build")
if(RLAB_CORE_EXCLUDE)
  list(FILTER RLAB_CORE_SOURCES EXCLUDE REGEX "${RLAB_CORE_EXCLUDE}")
endif()
add_library(rlab_core STATIC ${RLAB_CORE_SOURCES})
# Headers are included under the project prefix: #include <rlab/raster/zbuffer.h>.
target_include_directories(rlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# core never reads errno: lets sqrt, lrint and friends compile to single instructions.
# core never traps on floating-point exceptions: lets GCC turn a branch on a float
# comparison into a select, so the shading loops vectorise (shade_span.cpp). Neither
# flag changes a computed value (no reassociation, no fused multiply-add). Contraction into
# fused multiply-adds is off, so that the SIMD span shading rounds as the per-pixel path
# does even where the target has FMA (-march=native).
target_compile_options(rlab_core PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_compile_definitions(rlab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
if(RLAB_SIMD_CLONES)
  target_compile_definitions(rlab_core PRIVATE RLAB_SIMD_CLONES)  # simd_dispatch.h
endif()
target_link_libraries(rlab_core
  PUBLIC glm::glm OpenMP::OpenMP_CXX rlab_warnings
  PRIVATE TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader PkgConfig::STB JPEG::JPEG)
