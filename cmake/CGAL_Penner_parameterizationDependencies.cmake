# The dependencies of CGAL::Penner_parameterization: CGAL (with its Eigen support), Boost.Graph and,
# when enabled and found, MPFR with GMP (the high-precision layout), SuiteSparse's CHOLMOD (the
# Newton systems) and LEMON (the quad stage's quantization, quads/). The source tree's CMakeLists.txt
# and the installed package configuration both call penner_parameterization_link_dependencies(target),
# so that a downstream project gets the same dependencies as the package's own programs.
#
# Read: CGAL_PENNER_WITH_MPFR, CGAL_PENNER_WITH_CHOLMOD (ON when unset), CGAL_PENNER_WITH_QUADS (when
# unset: ON if LEMON is found; ON and not found is an error).

# LEMON is found by its header and library: Debian's liblemon-dev 1.3.1 ships a lemonConfig.cmake that
# names the static library only, and a lemon.pc whose libdir (/usr/lib) is not where the library is.
# Sets CGAL_PENNER_LEMON_FOUND.
macro(penner_parameterization_find_lemon)
  find_path(CGAL_PENNER_LEMON_INCLUDE_DIR lemon/network_simplex.h)
  find_library(CGAL_PENNER_LEMON_LIBRARY lemon)
  if(EXISTS "${CGAL_PENNER_LEMON_INCLUDE_DIR}/lemon/network_simplex.h" AND EXISTS "${CGAL_PENNER_LEMON_LIBRARY}")
    set(CGAL_PENNER_LEMON_FOUND ON)
  else()
    set(CGAL_PENNER_LEMON_FOUND OFF)
  endif()
endmacro()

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

  if(NOT DEFINED CGAL_PENNER_WITH_QUADS OR CGAL_PENNER_WITH_QUADS)
    penner_parameterization_find_lemon()
    if(CGAL_PENNER_LEMON_FOUND)
      # LEMON's INVALID is defined in its library, so the headers alone do not link
      target_include_directories(${target} SYSTEM INTERFACE ${CGAL_PENNER_LEMON_INCLUDE_DIR})
      target_link_libraries(${target} INTERFACE ${CGAL_PENNER_LEMON_LIBRARY})
      target_compile_definitions(${target} INTERFACE CGAL_PENNER_HAS_LEMON)
      message(STATUS "Penner_parameterization: LEMON found, quad stage enabled")
    elseif(CGAL_PENNER_WITH_QUADS)
      message(FATAL_ERROR "CGAL_PENNER_WITH_QUADS is ON but LEMON (Debian: liblemon-dev) was not found")
    endif()
  endif()
endmacro()
