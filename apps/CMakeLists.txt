add_executable(pcsd main.cpp)
target_link_libraries(pcsd PRIVATE pcsd::pipeline pcsd::metrics pcsd::experiments CLI11::CLI11 nlohmann_json::nlohmann_json)
pcsd_set_warnings(pcsd)
# Scripts and docs rely on build/pcsd.
set_target_properties(pcsd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
