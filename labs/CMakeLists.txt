# The labs (labs/README.md), in object libraries (every implementation and every test
# registers itself at static initialisation, so no object file may be dropped by the linker):
#   rlab_lab_reference  the reference solutions (labs/NN-name/reference.cpp); in the students'
#                       hand-out, which has no reference source, the archive it ships
#                       (labs/prebuilt/librlab_lab_reference.a, made by scripts/make-handout.sh)
#   rlab_lab_impls      the labs' list and each lab's other implementations: student.cpp,
#                       mutants/*.cpp (staff only), lab.cpp
#   rlab_lab_tests      the lab tests (tests.cpp, and tests_hidden.cpp where the tree has it:
#                       the hand-out does not) and the grader that lists and runs them
# and renderlab-grade, the grader without the window (for the sanitizer build and Gradescope).
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB RLAB_LAB_REFERENCE_SOURCES CONFIGURE_DEPENDS ${dir}/[0-9][0-9]-*/reference.cpp)
file(GLOB RLAB_LAB_IMPL_SOURCES CONFIGURE_DEPENDS
  ${dir}/framework/labs.cpp ${dir}/[0-9][0-9]-*/lab.cpp ${dir}/[0-9][0-9]-*/student.cpp
  ${dir}/[0-9][0-9]-*/mutants/*.cpp)
file(GLOB RLAB_LAB_TEST_SOURCES CONFIGURE_DEPENDS
  ${dir}/framework/lab_tests.cpp ${dir}/framework/grader.cpp
  ${dir}/[0-9][0-9]-*/tests.cpp ${dir}/[0-9][0-9]-*/tests_hidden.cpp)

if(RLAB_LAB_REFERENCE_SOURCES)
  add_library(rlab_lab_reference STATIC ${RLAB_LAB_REFERENCE_SOURCES})
  target_link_libraries(rlab_lab_reference PUBLIC rlab_core)
  target_include_directories(rlab_lab_reference PUBLIC ${dir})
elseif(EXISTS ${dir}/prebuilt/librlab_lab_reference.a)
  add_library(rlab_lab_reference STATIC IMPORTED)
  set_target_properties(rlab_lab_reference PROPERTIES IMPORTED_LOCATION ${dir}/prebuilt/librlab_lab_reference.a)
  target_link_libraries(rlab_lab_reference INTERFACE rlab_core)
else()
  message(FATAL_ERROR "labs/: neither reference.cpp files nor labs/prebuilt/librlab_lab_reference.a")
endif()

add_library(rlab_lab_impls OBJECT ${RLAB_LAB_IMPL_SOURCES})
target_link_libraries(rlab_lab_impls PUBLIC rlab_core "$<LINK_LIBRARY:WHOLE_ARCHIVE,rlab_lab_reference>")
target_include_directories(rlab_lab_impls PUBLIC ${dir})

add_library(rlab_lab_tests OBJECT ${RLAB_LAB_TEST_SOURCES})
target_link_libraries(rlab_lab_tests PUBLIC rlab_lab_impls doctest::doctest nlohmann_json::nlohmann_json)

add_executable(renderlab-grade framework/grade_main.cpp)
target_link_libraries(renderlab-grade PRIVATE rlab_lab_tests rlab_lab_impls)
