include(Catch)

add_executable(pcsd_tests
  test_main.cpp
  core/test_config.cpp core/test_registry.cpp core/test_io.cpp core/test_kdtree.cpp
  metrics/test_metrics.cpp
  baselines/test_mls.cpp)
target_include_directories(pcsd_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcsd_tests PRIVATE pcsd::pipeline pcsd::metrics Catch2::Catch2)
target_compile_definitions(pcsd_tests PRIVATE PCSD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
pcsd_set_warnings(pcsd_tests)
catch_discover_tests(pcsd_tests)

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:pcsd> ${PROJECT_SOURCE_DIR}/data)
