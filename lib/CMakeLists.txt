# One static library per module, linking only downward (../shared/STYLE.md):
#   core <- geometry <- pu <- enrichment <- space <- assembly <- physics <- problem <- fracture <- io
#                    <- quadrature <-/
#   core <- solvers;  space <- post
# A module's sources are every .cpp in its folder; a wrong include arrow is a link error.
function(pum_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(pum_${name} STATIC ${sources})
    target_include_directories(pum_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(pum_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  else()
    add_library(pum_${name} INTERFACE)
    target_include_directories(pum_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(pum_${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

find_package(OpenMP REQUIRED)  # the pragmas of core/parallel.hpp are in a header: PUBLIC
pum_module(core DEPS Eigen3::Eigen OpenMP::OpenMP_CXX)
find_package(CGAL 5.5 REQUIRED)
# CGAL only inside geometry/mesh_generation.cpp, the natural-neighbour files and
# quadrature/crack_quadrature.cpp (the constrained triangulation of cut cells): slow to compile.
pum_module(geometry DEPS pum_core Boost::boost PRIVATE_DEPS CGAL::CGAL)
pum_module(pu DEPS pum_geometry pum_quadrature PRIVATE_DEPS CGAL::CGAL)
pum_module(quadrature DEPS pum_geometry PRIVATE_DEPS CGAL::CGAL)
pum_module(enrichment DEPS pum_pu)
pum_module(space DEPS pum_pu pum_enrichment pum_quadrature pum_solvers)
pum_module(solvers DEPS pum_core pum_suitesparse)
# muparser (Debian's libmuparser-dev) has no CMake config: pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
pum_module(post DEPS pum_space pum_quadrature PRIVATE_DEPS PkgConfig::MUPARSER)
pum_module(assembly DEPS pum_space pum_quadrature pum_solvers pum_post)
pum_module(physics DEPS pum_assembly pum_post)
pum_module(problem DEPS pum_physics pum_assembly)
pum_module(fracture DEPS pum_problem)
pum_module(io DEPS pum_problem pum_fracture nlohmann_json::nlohmann_json)
