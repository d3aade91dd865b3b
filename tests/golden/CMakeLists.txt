# Golden images: gallery scenes against pictures in tests/golden/images/ (label golden).
add_executable(texel_golden test_gallery_golden.cpp)
target_link_libraries(texel_golden PRIVATE texel GTest::gtest_main)
target_compile_definitions(texel_golden PRIVATE TEXEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                TEXEL_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_compile_options(texel_golden PRIVATE ${TEXEL_WARNINGS})
set_target_properties(texel_golden PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
gtest_discover_tests(texel_golden DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden)
