# Every test source is a GoogleTest typed suite instantiated for each backend in the build.
add_library(sphfrac_test_main STATIC test_main.cpp)
target_link_libraries(sphfrac_test_main PUBLIC sphfrac_kernels_headers GTest::gtest sphfrac_warnings)
target_include_directories(sphfrac_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

include(GoogleTest)
function(sphfrac_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sphfrac_test_main ${SPHFRAC_TEST_EXTRA_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                       ENVIRONMENT "OMP_PROC_BIND=false")
endfunction()

file(GLOB _material_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/material/*.cpp)
if(_material_tests)
  sphfrac_add_gtest(test_material ${_material_tests})
endif()
file(GLOB _sph_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sph/*.cpp)
if(_sph_tests)
  sphfrac_add_gtest(test_sph ${_sph_tests})
endif()
