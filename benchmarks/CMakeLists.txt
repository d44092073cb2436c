# Google Benchmark: the building blocks (bench_core.cpp) and every registered stage variant plus the
# whole pipeline (bench_stages.cpp). JSON with --benchmark_format=json.
add_executable(pcsd_bench bench_core.cpp)
target_include_directories(pcsd_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(pcsd_bench PRIVATE pcsd::pipeline pcsd::metrics benchmark::benchmark_main)
pcsd_set_warnings(pcsd_bench)

add_executable(pcsd_bench_stages bench_stages.cpp)
target_include_directories(pcsd_bench_stages PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(pcsd_bench_stages PRIVATE pcsd::pipeline benchmark::benchmark)
target_compile_definitions(pcsd_bench_stages PRIVATE PCSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pcsd_set_warnings(pcsd_bench_stages)

set_target_properties(pcsd_bench pcsd_bench_stages PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
