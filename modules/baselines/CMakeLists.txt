pcsd_add_module(baselines
  SOURCES src/bilateral.cpp src/mls.cpp src/nlm.cpp src/register.cpp
  DEPS pcsd::core)

# Optional baselines: only when asked for (PCSD_WITH_PCL / PCSD_WITH_CGAL), never needed by the core.
if(PCSD_WITH_PCL)
  # Debian 12's PCL config refers to VTK targets that need MPI (its C target too) found first.
  enable_language(C)
  find_package(MPI REQUIRED COMPONENTS C CXX)
  find_package(PCL 1.10 REQUIRED COMPONENTS common search kdtree surface)
  target_sources(pcsd_baselines PRIVATE src/pcl_mls.cpp)
  target_include_directories(pcsd_baselines SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(pcsd_baselines PRIVATE ${PCL_LIBRARIES})
  target_compile_definitions(pcsd_baselines PUBLIC PCSD_WITH_PCL)
endif()
if(PCSD_WITH_CGAL)
  find_package(CGAL REQUIRED)
  find_package(TBB QUIET)
  target_sources(pcsd_baselines PRIVATE src/cgal_smoothing.cpp)
  target_link_libraries(pcsd_baselines PRIVATE CGAL::CGAL)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(pcsd_baselines PRIVATE CGAL::TBB_support)
  elseif(TBB_FOUND)
    target_link_libraries(pcsd_baselines PRIVATE TBB::tbb)
    target_compile_definitions(pcsd_baselines PRIVATE CGAL_LINKED_WITH_TBB)
  endif()
  target_compile_definitions(pcsd_baselines PUBLIC PCSD_WITH_CGAL)
endif()
