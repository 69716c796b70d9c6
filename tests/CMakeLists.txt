# Every tests/test_<name>.cpp is one GoogleTest executable registered as ctest "<name>".
# A file named test_<name>_mpi.cpp is also registered on 2 MPI ranks as "<name>_np2".
# Tests find their data through FSILAB_SOURCE_DIR and their scratch space through
# FSILAB_TEST_OUTPUT_DIR (one folder per test, under the build tree).
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(mpirun ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe)
foreach(src ${test_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${stem})
  add_executable(${stem} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_main.cpp)
  target_compile_options(${stem} PRIVATE ${FSILAB_WARNINGS})
  target_link_libraries(${stem} PRIVATE ${FSILAB_MODULES} GTest::gtest)
  target_include_directories(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(outdir ${CMAKE_CURRENT_BINARY_DIR}/output/${name})
  target_compile_definitions(${stem} PRIVATE
    FSILAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FSILAB_BINARY="$<TARGET_FILE:fsilab>"
    FSILAB_TEST_OUTPUT_DIR="${outdir}"
    MPIEXEC="${MPIEXEC_EXECUTABLE}")
  file(READ ${src} text)
  if(text MATCHES "FSILAB_BINARY")  # only the command-line tests need the app built first
    add_dependencies(${stem} fsilab)
  endif()
  if(name MATCHES "_mpi$")
    string(REGEX REPLACE "_mpi$" "" base ${name})
    add_test(NAME ${base} COMMAND ${mpirun} -np 1 $<TARGET_FILE:${stem}>)
    add_test(NAME ${base}_np2 COMMAND ${mpirun} -np 2 $<TARGET_FILE:${stem}>)
    set_tests_properties(${base} ${base}_np2 PROPERTIES PROCESSORS 2)
  else()
    add_test(NAME ${name} COMMAND $<TARGET_FILE:${stem}>)
  endif()
endforeach()
