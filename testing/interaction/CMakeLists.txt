# The modeller's tests: recorded interactions replayed for every mode, picking in each view, a
# random-event test. They need an X server; without DISPLAY they start a private Xvfb (the
# same code as human's own, app/private_x_server.cpp).
find_package(GTest REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore IOImage ImagingCore InteractionStyle
             RenderingCore RenderingFreeType RenderingOpenGL2)

add_library(human_interaction_harness STATIC harness.cpp scenarios.cpp
                                             ${PROJECT_SOURCE_DIR}/app/private_x_server.cpp)
target_include_directories(human_interaction_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                            ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(human_interaction_harness PUBLIC human_widgets GTest::gtest)
target_compile_definitions(human_interaction_harness PUBLIC
  HUMAN_DATA_DIR="${HUMAN_DATA_DIR}"
  HUMAN_INTERACTION_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HUMAN_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/out")
vtk_module_autoinit(TARGETS human_interaction_harness MODULES ${VTK_LIBRARIES})

add_executable(human_record_logs record_logs.cpp)
target_link_libraries(human_record_logs PRIVATE human_interaction_harness)

add_executable(human_modeller_tests modeller_test.cpp key_bindings_test.cpp)
target_link_libraries(human_modeller_tests PRIVATE human_interaction_harness GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(human_modeller_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "interaction" TIMEOUT 300)

add_executable(human_edit_bench bench_edit.cpp)
target_link_libraries(human_edit_bench PRIVATE human_interaction_harness)

