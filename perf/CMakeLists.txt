# sphfrac-bench: the performance suite of issue 5 (perf/README.md). It links the driver's
# specimen and model set-up so the flawed gypsum specimen is built exactly as a run builds it.
add_executable(sphfrac-bench
  bench.cpp
  report.cpp
  setup.cpp)
target_include_directories(sphfrac-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphfrac-bench PRIVATE sphfrac_driver_parts CLI11::CLI11 sphfrac_warnings)
target_compile_definitions(sphfrac-bench PRIVATE
  SPHFRAC_BENCH_DEFAULT_CASE="${PROJECT_SOURCE_DIR}/cases/wong_flaw_45.toml")

# sphfrac-partition (MPI builds): Zoltan's RCB, RIB and HSFC on a case's particles, the
# measurement behind the MPI domain's choice of RCB (perf/RESULTS_MPI.md).
if(SPHFRAC_MPI)
  add_executable(sphfrac-partition partition_compare.cpp)
  target_link_libraries(sphfrac-partition PRIVATE sphfrac_driver_parts CLI11::CLI11 sphfrac_warnings)
endif()
