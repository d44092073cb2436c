# The experiment harness behind `pcsd experiment`.
add_library(pcsd_experiments STATIC src/experiment.cpp src/report.cpp src/results_file.cpp)
target_include_directories(pcsd_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pcsd_experiments PUBLIC pcsd::pipeline pcsd::metrics)
target_compile_definitions(pcsd_experiments PRIVATE PCSD_EXPERIMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
pcsd_set_warnings(pcsd_experiments)
add_library(pcsd::experiments ALIAS pcsd_experiments)
