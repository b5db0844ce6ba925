# unit/<module>/ mirrors modules/; integration/ reads ../shared/data in place.
add_subdirectory(support)
sf_add_subdirectories(unit)
if(EXISTS "${SF_SHARED_DATA_DIR}/population")
  add_subdirectory(integration)
else()
  message(WARNING "No ground-truth data at ${SF_SHARED_DATA_DIR}: integration tests not built")
endif()
# bench/<name>/: Google Benchmark programs (built when SF_BUILD_BENCHMARKS is ON).
sf_add_subdirectories(bench)
if(SF_BUILD_GUI)
  add_subdirectory(gui)
endif()
