# One folder per lab; each adds its graded suite (see labs/README.md).
file(GLOB RLAB_LAB_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lab*)
foreach(dir ${RLAB_LAB_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
