pcsd_add_module(similarity
  SOURCES src/ceres_point_to_plane.cpp src/icp.cpp src/quadratic_distance.cpp src/register.cpp
  DEPS pcsd::core Ceres::ceres)
