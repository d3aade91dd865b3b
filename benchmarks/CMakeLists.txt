# benchmarks/: the Google Benchmark suite of the hot kernels (texel_benchmarks, behind
# TEXEL_BUILD_BENCHMARKS, ON when libbenchmark-dev is found) and glbench, the four SCENES.md
# scenes timed on Mesa's llvmpipe for scripts/perf-compare (when EGL and libOpenGL are found),
# and texel_scaling, frame time against resolution, triangles and texture size for
# scripts/perf-plots (always: it needs only libtexel).
find_package(benchmark QUIET)
option(TEXEL_BUILD_BENCHMARKS "Build the Google Benchmark suite of the hot kernels" ${benchmark_FOUND})
if(TEXEL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(texel_benchmarks kernels.cpp)
  target_link_libraries(texel_benchmarks PRIVATE texel benchmark::benchmark)
  target_compile_options(texel_benchmarks PRIVATE ${TEXEL_WARNINGS})
  set_target_properties(texel_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

add_executable(texel_scaling scaling.cpp)
target_link_libraries(texel_scaling PRIVATE texel CLI11::CLI11)
target_compile_options(texel_scaling PRIVATE ${TEXEL_WARNINGS})
set_target_properties(texel_scaling PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL QUIET COMPONENTS EGL OpenGL)
if(OpenGL_EGL_FOUND AND OpenGL_OpenGL_FOUND AND TARGET OpenGL::EGL AND TARGET OpenGL::OpenGL)
  add_executable(glbench glbench.cpp)
  target_link_libraries(glbench PRIVATE OpenGL::EGL OpenGL::OpenGL glm::glm)
  target_include_directories(glbench SYSTEM PRIVATE ${TEXEL_STB_INCLUDE_DIR})
  set_target_properties(glbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
