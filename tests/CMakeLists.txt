# Each folder under tests/ with a CMakeLists.txt registers its own tests (see cmake/FsiTesting.cmake).
add_subdirectory(support)
file(GLOB _children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child IN LISTS _children)
  get_filename_component(_name ${child} NAME)
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt AND NOT _name STREQUAL "support")
    add_subdirectory(${child})
  endif()
endforeach()
