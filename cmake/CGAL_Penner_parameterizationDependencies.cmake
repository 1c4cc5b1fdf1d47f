# The dependencies of CGAL::Penner_parameterization: CGAL (with its Eigen support), Boost.Graph and,
# when enabled and found, MPFR with GMP (the high-precision layout) and SuiteSparse's CHOLMOD (the
# Newton systems). The source tree's CMakeLists.txt and the installed package configuration both
# call penner_parameterization_link_dependencies(target), so that a downstream project gets the
# same dependencies as the package's own programs.
#
# Read: CGAL_PENNER_WITH_MPFR, CGAL_PENNER_WITH_CHOLMOD (ON when unset).

macro(penner_parameterization_link_dependencies target)
  find_package(CGAL 5.5 REQUIRED)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(Boost 1.74 REQUIRED COMPONENTS graph)
  include(CGAL_Eigen3_support)
  target_link_libraries(${target} INTERFACE CGAL::CGAL CGAL::Eigen3_support Boost::graph)

  if(NOT DEFINED CGAL_PENNER_WITH_MPFR OR CGAL_PENNER_WITH_MPFR)
    find_path(CGAL_PENNER_MPFR_INCLUDE_DIR mpfr.h)
    find_library(CGAL_PENNER_MPFR_LIBRARY mpfr)
    find_library(CGAL_PENNER_GMP_LIBRARY gmp)
    if(CGAL_PENNER_MPFR_INCLUDE_DIR AND CGAL_PENNER_MPFR_LIBRARY AND CGAL_PENNER_GMP_LIBRARY)
      target_link_libraries(${target} INTERFACE ${CGAL_PENNER_MPFR_LIBRARY} ${CGAL_PENNER_GMP_LIBRARY})
      target_compile_definitions(${target} INTERFACE CGAL_PENNER_HAS_MPFR)
      message(STATUS "Penner_parameterization: MPFR high-precision layout enabled")
    else()
      message(WARNING "MPFR not found: the high-precision layout fallback is unavailable")
    endif()
  endif()

  if(NOT DEFINED CGAL_PENNER_WITH_CHOLMOD OR CGAL_PENNER_WITH_CHOLMOD)
    find_path(CGAL_PENNER_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
    find_library(CGAL_PENNER_CHOLMOD_LIBRARY cholmod)
    if(CGAL_PENNER_CHOLMOD_INCLUDE_DIR AND CGAL_PENNER_CHOLMOD_LIBRARY)
      target_include_directories(${target} SYSTEM INTERFACE ${CGAL_PENNER_CHOLMOD_INCLUDE_DIR})
      target_link_libraries(${target} INTERFACE ${CGAL_PENNER_CHOLMOD_LIBRARY})
      target_compile_definitions(${target} INTERFACE CGAL_PENNER_HAS_CHOLMOD)
      message(STATUS "Penner_parameterization: CHOLMOD enabled")
    else()
      message(WARNING "CHOLMOD not found: Eigen's SimplicialLDLT is used instead")
    endif()
  endif()
endmacro()
