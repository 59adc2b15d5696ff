find_package(benchmark REQUIRED)

# Spec families (generators shared by the micro-benchmarks and the comparison harness).
file(GLOB family_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/families/*.cpp")
add_library(gr1x_families STATIC ${family_sources})
target_include_directories(gr1x_families PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(gr1x_families PUBLIC gr1x_spec PRIVATE gr1x_warnings)

file(GLOB micro_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp")
foreach(src ${micro_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE gr1x_families gr1x_explain benchmark::benchmark gr1x_warnings)
  target_compile_definitions(bench_${name} PRIVATE GR1X_SHARED_DIR="${GR1X_SHARED_DIR}"
                                                   GR1X_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
