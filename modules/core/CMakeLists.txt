pcsd_add_module(core
  SOURCES src/config.cpp src/error.cpp src/geometry.cpp src/io.cpp src/io_off.cpp src/io_ply.cpp src/io_xyz.cpp
          src/kdtree.cpp src/local_fit.cpp src/summary.cpp
  DEPS Eigen3::Eigen nanoflann::nanoflann yaml-cpp fmt::fmt Threads::Threads)
target_link_libraries(pcsd_core PRIVATE nlohmann_json::nlohmann_json)
