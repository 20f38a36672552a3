find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

add_executable(human_unit_tests
  unit/basis_test.cpp
  unit/body_test.cpp
  unit/io_test.cpp
  unit/shapes_test.cpp
  unit/tessellate_test.cpp
  unit/test_models.cpp
)
target_include_directories(human_unit_tests PRIVATE unit)
target_link_libraries(human_unit_tests PRIVATE human_core GTest::gtest GTest::gtest_main)
target_compile_definitions(human_unit_tests PRIVATE HUMAN_DATA_DIR="${HUMAN_DATA_DIR}")
include(GoogleTest)
gtest_discover_tests(human_unit_tests DISCOVERY_TIMEOUT 60)

add_executable(bench bench/bench_tessellate.cpp unit/test_models.cpp)
target_include_directories(bench PRIVATE unit)
target_link_libraries(bench PRIVATE human_core benchmark::benchmark)
target_compile_definitions(bench PRIVATE HUMAN_DATA_DIR="${HUMAN_DATA_DIR}")

if(HUMAN_WITH_VTK AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regression/CMakeLists.txt)
  add_subdirectory(regression)
endif()
