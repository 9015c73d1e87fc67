# Every folder below tests/ with a CMakeLists.txt is a test group (unit/<core>, fmi, integration...).
include(GoogleTest)
set(FLEXFLIGHT_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data CACHE PATH "Reference data (../shared/data)")
file(GLOB_RECURSE test_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(SORT test_lists)
foreach(l ${test_lists})
  get_filename_component(d ${l} DIRECTORY)
  add_subdirectory(${d})
endforeach()
