# Launcher scripts installed beside the programs in build/bin: fsirun (one scene, coupled or alone)
# and fsi-plot-tip (the tip displacement plot fsirun draws after a coupled run).
# configure_file records the source tree in fsirun (scene names resolve against configs/) and makes
# CMake re-copy a script whenever it changes. Included once, from the top level or from tests/fsi.
get_property(_fsi_scripts_done GLOBAL PROPERTY FSI_SCRIPTS_CONFIGURED)
if(NOT _fsi_scripts_done)
  set_property(GLOBAL PROPERTY FSI_SCRIPTS_CONFIGURED TRUE)
  set(FSI_SOURCE_DIR ${PROJECT_SOURCE_DIR})
  foreach(script fsirun fsi-plot-tip)
    configure_file(${CMAKE_CURRENT_LIST_DIR}/${script} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${script}
                   @ONLY USE_SOURCE_PERMISSIONS)
  endforeach()
endif()
