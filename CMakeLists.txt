cmake_minimum_required(VERSION 3.25)
project(texel VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Texture mapping on the CPU, as OpenGL specifies it")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TEXEL_BUILD_TESTS "Build the tests" ON)
option(TEXEL_BUILD_EXAMPLES "Build the examples" ON)
option(TEXEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)

find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
# ISA-L's igzip: the PNG writer's deflate (src/image/png_writer.cpp).
find_path(TEXEL_ISAL_INCLUDE_DIR isa-l/igzip_lib.h REQUIRED)
find_library(TEXEL_ISAL_LIBRARY isal REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(TEXEL_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
find_path(TEXEL_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

if(TEXEL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(TEXEL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-missing-field-initializers)  # designated initializers may leave defaults

configure_file(include/texel/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/texel/version.hpp @ONLY)

# --- the library ---------------------------------------------------------------------------
add_library(texel
  src/math.cpp
  src/huge_pages.cpp
  src/mapping/projector.cpp
  src/mapping/corresponder.cpp
  src/mapping/stretch.cpp
  src/image/image.cpp
  src/image/io.cpp
  src/image/png_writer.cpp
  src/image/hdr.cpp
  src/image/checker.cpp
  src/image/compare.cpp
  src/image/procedural.cpp
  src/texture/format.cpp
  src/texture/texture.cpp
  src/texture/mipmap.cpp
  src/texture/sample.cpp
  src/texture/filter_rgba8.cpp
  src/texture/filter_rgba8_pair.cpp
  src/texture/environment.cpp
  src/texture/procedural_environment.cpp
  src/texture/texture_unit.cpp
  src/pipeline/vertex_array.cpp
  src/pipeline/framebuffer.cpp
  src/pipeline/tile_buffer.cpp
  src/pipeline/context.cpp
  src/pipeline/thread_pool.cpp
  src/pipeline/simd.cpp
  src/pipeline/depth_pass.cpp
  src/geometry/mesh.cpp
  src/geometry/obj.cpp
  src/geometry/obj_reader.cpp
  src/geometry/polygon.cpp
  src/geometry/gltf.cpp
  src/geometry/tangents.cpp
  src/geometry/displacement.cpp
  src/geometry/primitives.cpp
  src/geometry/projection.cpp
  src/geometry/obj_writer.cpp
  src/geometry/gltf_writer.cpp
  src/geometry/parametric.cpp
  src/geometry/bezier.cpp
  src/geometry/teapot.cpp
  src/geometry/terrain.cpp
  src/geometry/morph_targets.cpp
  src/scene/camera.cpp
  src/scene/model.cpp
  src/scene/render.cpp
  src/scene/builtin.cpp
  src/scene/panels.cpp
  src/scene/bench_scenes.cpp
  src/scene/scene_render.cpp
  src/scene/skybox.cpp
  src/shading/blinn_bump_pair.cpp
  src/shading/environment_map.cpp
  src/scene/edge_lines.cpp
  src/scene/particles.cpp
  src/scene/gallery.cpp
  src/scene/names.cpp
  src/scene/scene_file.cpp
  src/scene/scene_file_keys.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/gallery_scenes.cpp
)
# scenes/gallery/*.json, embedded so that `texel gallery` needs no files at run time.
file(GLOB TEXEL_GALLERY_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/gallery/*.json)
list(SORT TEXEL_GALLERY_SCENES)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/gallery_scenes.cpp
  COMMAND ${CMAKE_COMMAND} "-DFILES=${TEXEL_GALLERY_SCENES}" -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/gallery_scenes.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_scenes.cmake
  DEPENDS ${TEXEL_GALLERY_SCENES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_scenes.cmake
  COMMENT "Embedding the gallery's scene files" VERBATIM)
add_library(texel::texel ALIAS texel)
# The SIMD kernels give the scalar path's bits only if no multiply-add is fused (simd.hpp).
set_source_files_properties(src/texture/filter_rgba8.cpp src/texture/filter_rgba8_pair.cpp src/pipeline/depth_pass.cpp
                            src/shading/blinn_bump_pair.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)
target_include_directories(texel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(texel SYSTEM PRIVATE ${TEXEL_STB_INCLUDE_DIR})
target_include_directories(texel SYSTEM PRIVATE ${TEXEL_TINYGLTF_INCLUDE_DIR})
target_include_directories(texel SYSTEM PRIVATE ${TEXEL_ISAL_INCLUDE_DIR})
target_link_libraries(texel PUBLIC glm::glm Threads::Threads PRIVATE ZLIB::ZLIB ${TEXEL_ISAL_LIBRARY} nlohmann_json::nlohmann_json)
target_compile_options(texel PRIVATE ${TEXEL_WARNINGS})
set_target_properties(texel PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- the command line ----------------------------------------------------------------------
add_executable(texel-cli apps/texel/main.cpp apps/texel/parse.cpp apps/texel/render_command.cpp
               apps/texel/compare_command.cpp apps/texel/project_command.cpp apps/texel/projector_options.cpp
               apps/texel/bench_command.cpp apps/texel/animation_output.cpp
               apps/texel/gallery_command.cpp apps/texel/allocation.cpp)
set_target_properties(texel-cli PROPERTIES OUTPUT_NAME texel RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(texel-cli PRIVATE texel CLI11::CLI11)
target_compile_options(texel-cli PRIVATE ${TEXEL_WARNINGS})

# --- examples, reference renderer, tests ---------------------------------------------------
if(TEXEL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
add_subdirectory(tools/glref)
add_subdirectory(benchmarks)  # texel_benchmarks (Google Benchmark) and glbench (llvmpipe timing)
if(TEXEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- install: library, headers, CLI, CMake package -----------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS texel EXPORT texelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS texel-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/texel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/texel/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texel)
install(EXPORT texelTargets NAMESPACE texel:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/texel)
configure_package_config_file(cmake/texelConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/texelConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/texel)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/texelConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/texelConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/texelConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/texel)
