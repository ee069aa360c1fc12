# fsi::postprocess — what is made of a coupled run's output once the programs have written it: the
# time-series reader (qoi.csv, solid-qoi.csv), the periodic statistics of Turek & Hron, the joined
# series and the run's summary, and the `fsi-statistics` tool in build/bin/. Depends on common only:
# neither program parses the other's files.
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(fsi_postprocess STATIC ${_src})
target_include_directories(fsi_postprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fsi_postprocess PUBLIC fsi::common)
add_library(fsi::postprocess ALIAS fsi_postprocess)

# Re-analyse a finished coupled run's statistics with other settings (no re-run).
add_executable(fsi-statistics app/fsi_statistics.cpp)
target_link_libraries(fsi-statistics PRIVATE fsi::postprocess)
