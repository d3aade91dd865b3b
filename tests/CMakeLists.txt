find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: every tests/unit/*.cpp, one binary, label "unit" (also run under the sanitizers).
file(GLOB TEXEL_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(texel_tests ${TEXEL_UNIT_TESTS})
target_link_libraries(texel_tests PRIVATE texel GTest::gtest_main nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(texel_tests PRIVATE ${TEXEL_WARNINGS})
target_compile_definitions(texel_tests PRIVATE TEXEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(texel_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
gtest_discover_tests(texel_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Command-line tests (tests/cli/CMakeLists.txt) and the conformance suite against Mesa
# (tests/conformance/CMakeLists.txt), when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
add_subdirectory(fidelity)
add_subdirectory(golden)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()

# cmake --install, then another project's find_package(texel) builds and runs against it.
add_test(NAME install.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 300)
