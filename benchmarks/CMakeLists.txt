# Every benchmarks/bench_<name>.cpp is one executable; benchmarks are run by hand (see
# benchmarks/README.md), never by ctest.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  add_executable(${stem} ${src})
  target_compile_options(${stem} PRIVATE ${FSILAB_WARNINGS})
  target_link_libraries(${stem} PRIVATE ${FSILAB_MODULES})
endforeach()
