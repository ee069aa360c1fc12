# Units of the coupled run's post-processing (fsi::postprocess): the time-series readers, the
# periodic statistics, the solid series' reader. The fsi-statistics tool is run in tests/fsi.
fsi_add_gtest(NAME postprocess_statistics
              SOURCES periodic_statistics_test.cpp qoi_table_test.cpp
              LIBS fsi::postprocess LABELS unit)
