include(Catch)

add_executable(pcsd_tests
  test_main.cpp
  core/test_config.cpp core/test_registry.cpp core/test_io.cpp core/test_kdtree.cpp core/test_local_fit.cpp
  metrics/test_metrics.cpp
  baselines/test_mls.cpp
  sampling/test_fps.cpp laplacian/test_laplacian.cpp shrinkage/test_shrinkage.cpp
  aggregation/test_aggregation.cpp
  pipeline/test_pipeline_config.cpp pipeline/test_pipeline.cpp pipeline/test_noise_estimate.cpp pipeline/test_sigma_check.cpp
  pipeline/test_coefficient_noise.cpp pipeline/test_plugin.cpp pipeline/test_tiled.cpp
  contracts/test_contracts.cpp support_tests/test_support.cpp experiments/test_experiment.cpp)
target_include_directories(pcsd_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcsd_tests PRIVATE pcsd::pipeline pcsd::metrics pcsd::experiments Catch2::Catch2)
target_compile_definitions(pcsd_tests PRIVATE PCSD_DATA_DIR="${PROJECT_SOURCE_DIR}/data" PCSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pcsd_set_warnings(pcsd_tests)
set_target_properties(pcsd_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
catch_discover_tests(pcsd_tests)

add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:pcsd> ${PROJECT_SOURCE_DIR}/data)
if(PCSD_WITH_MPI)
  add_test(NAME mpi COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_mpi.sh $<TARGET_FILE:pcsd> ${PROJECT_SOURCE_DIR}/data)
endif()
add_test(NAME bad_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_inputs.sh $<TARGET_FILE:pcsd> ${PROJECT_SOURCE_DIR}/data)
add_test(NAME crease_errors COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_crease_errors.sh $<TARGET_FILE:pcsd> ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(crease_errors PROPERTIES SKIP_RETURN_CODE 77)  # without Debian's python3-numpy
add_test(NAME assemble_results COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_assemble_results.sh $<TARGET_FILE:pcsd> ${PROJECT_SOURCE_DIR}/data)
