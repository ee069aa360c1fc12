# Tests of the immersed FSI: units of the coupled drivers, and whole coupled runs of the
# two programs through build/bin/fsirun on the tiny scene configs/fsi-tiny.

# fsirun and fsi-plot-tip land in build/bin (scripts/CMakeLists.txt; it guards against a second
# inclusion, e.g. once the top level adds it too).
get_property(_fsi_scripts_done GLOBAL PROPERTY FSI_SCRIPTS_CONFIGURED)
if(NOT _fsi_scripts_done)
  add_subdirectory(${PROJECT_SOURCE_DIR}/scripts ${PROJECT_BINARY_DIR}/scripts)
endif()

fsi_add_gtest(NAME fsi_solid_side SOURCES extra_inertia_test.cpp critical_step_test.cpp
              LIBS fsi::solid LABELS unit)
fsi_add_mpi_gtest(NAME fsi_time_step_agreement SOURCES time_step_agreement_test.cpp
                  LIBS fsi::fluid fsi::solid RANKS 2 LABELS mpi coupling)

# The `fluid` program dispatches to its coupled driver (fluid/app/main.cpp) but fluid/CMakeLists.txt
# links it with the solver library only; link the coupled part here until that file does.
if(TARGET fluid AND TARGET fsi_fluid_coupled)
  target_link_libraries(fluid PRIVATE fsi_fluid_coupled)
endif()

# Whole coupled runs through fsirun (fsi_program_test.cpp): one ctest test per case, each with the
# Open MPI environment of the harness. The regression names carry the fluid rank count.
add_executable(fsi_program_test fsi_program_test.cpp)
target_link_libraries(fsi_program_test PRIVATE fsi::fluid GTest::gtest GTest::gtest_main)
set_target_properties(fsi_program_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
if(TARGET fluid AND TARGET solid)
  add_dependencies(fsi_program_test fluid solid fsi-statistics mirror-msh)
endif()
set(_fsi_program_cases
    "fsi_regression.np1|FsiRegression.TipAfter500StepsOnOneFluidRank|regression,coupling"
    "fsi_regression.np2|FsiRegression.TipAfter500StepsOnTwoFluidRanks|regression,coupling"
    "fsi_regression.quadrature_np1|FsiRegression.QuadraturePointCouplingTipAfter500StepsOnOneFluidRank|regression,coupling"
    "fsi_regression.quadrature_np2|FsiRegression.QuadraturePointCouplingTipAfter500StepsOnTwoFluidRanks|regression,coupling"
    "fsi_symmetry.nodes|FsiSymmetry.MirroredMeshesGiveTheMirroredMotionWithNodalCoupling|regression,coupling"
    "fsi_symmetry.quadrature|FsiSymmetry.MirroredMeshesGiveTheMirroredMotionWithQuadratureCoupling|regression,coupling"
    "fsi_stability.dt_above_critical|FsiStability.StepAboveTheCriticalStepIsRefusedBeforeTheFirstStep|coupling"
    "fsi_stability.dt_above_critical_unchecked|FsiStability.UncheckedStepAboveTheCriticalStepStopsWithADiagnosisNotNaN|coupling"
    "fsi_stability.soft_flag|FsiStability.TenTimesSofterFlagRunsWithTheAutomaticStep|coupling"
    "fsi_stability.stiff_flag|FsiStability.TenTimesStifferFlagRunsWithTheAutomaticStep|coupling"
    "fsi_stability.density_ratio_0.5|FsiStability.LighterFlagHalfTheFluidDensity|coupling"
    "fsi_stability.density_ratio_2|FsiStability.DenserFlagTwiceTheFluidDensity|coupling"
    "fsi_stability.density_ratio_10|FsiStability.DenserFlagTenTimesTheFluidDensity|coupling"
    "fsi_stability.quadrature_dt_above_limit|FsiStability.QuadratureCouplingStepAboveTheFluidCellLimitIsRefused|coupling"
    "fsi_stability.quadrature_dt_above_limit_unchecked|FsiStability.QuadratureCouplingUncheckedStepAboveTheLimitStopsWithADiagnosisNotNaN|coupling"
    "fsi_stability.quadrature_extremes|FsiStability.QuadratureCouplingStiffAndDenseFlagsRunWithTheAutomaticStep|coupling"
    "fsi_stability.strong_deformation|FsiStability.StronglyDeformingFlagKeepsPositiveJacobianOrStopsNamingTheCell|coupling"
    "fsirun.mpmd_command|Fsirun.ComposesTheMpmdCommandOfACoupledScene|unit"
    "fsirun.alone|Fsirun.RunsAOneProgramSceneAlone|unit"
    "fsirun.unknown_scene|Fsirun.RefusesAnUnknownSceneListingTheKnownOnes|unit"
    "fsi_statistics.reanalyse|FsiStatistics.ReanalysesARunDirectoryWithOtherSettings|unit"
    "fsi_statistics.running|FsiStatistics.AnalysesARunStillGoingFromItsTwoSeries|unit"
    "fsi_statistics.parts|FsiStatistics.JoinsThePartsOfAResumedRun|unit"
    "fsi_statistics.bad_input|FsiStatistics.RefusesWhatIsNotACoupledRunDirectory|unit,badinput")
foreach(_case IN LISTS _fsi_program_cases)
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _filter)
  list(GET _parts 2 _labels)
  string(REPLACE "," ";" _labels "${_labels}")
  add_test(NAME ${_name} COMMAND fsi_program_test --gtest_filter=${_filter}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set_tests_properties(${_name} PROPERTIES LABELS "${_labels}" TIMEOUT 600 PROCESSORS 2)
  fsi_set_mpi_env(${_name})
  fsi_fail_if_no_gtest_ran(${_name})
endforeach()

# The 3D slab of fsi-tiny (configs/fsi-tiny-slab) against the 2D scene, and on 1 and 2 fluid ranks
# (slab_program_test.cpp).
add_executable(fsi_slab_test slab_program_test.cpp)
target_link_libraries(fsi_slab_test PRIVATE fsi::postprocess GTest::gtest GTest::gtest_main)
set_target_properties(fsi_slab_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
if(TARGET fluid AND TARGET solid)
  add_dependencies(fsi_slab_test fluid solid)
endif()
foreach(_case IN ITEMS "fsi_slab.follows_2d_np1|FsiSlab.FollowsThe2DSceneOnOneFluidRank"
                       "fsi_slab.follows_2d_np2|FsiSlab.FollowsThe2DSceneOnTwoFluidRanks"
                       "fsi_slab.quadrature_follows_2d_np1|FsiSlab.QuadratureCouplingFollowsThe2DSceneOnOneFluidRank"
                       "fsi_slab.rank_independence|FsiSlab.OneAndTwoFluidRanksAgreeAfter100Steps"
                       "fsi_slab.quadrature_rank_independence|FsiSlab.QuadratureCouplingOneAndTwoFluidRanksAgreeAfter100Steps")
  string(REPLACE "|" ";" _parts "${_case}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _filter)
  add_test(NAME ${_name} COMMAND fsi_slab_test --gtest_filter=${_filter}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  set_tests_properties(${_name} PROPERTIES LABELS "regression;coupling;mpi" TIMEOUT 300
                       PROCESSORS 3)
  fsi_set_mpi_env(${_name})
  fsi_fail_if_no_gtest_ran(${_name})
endforeach()
