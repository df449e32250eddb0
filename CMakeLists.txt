cmake_minimum_required(VERSION 3.25)
project(pum LANGUAGES CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PUM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PUM_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
if(PUM_SANITIZE)
  # UBSan without its vptr, alignment and null checks: together they made a sanitized translation
  # unit compile 1.4-1.7x slower (CPU time, g++ 12 -O1: a test TU 11.5 s -> 6.6 s, the CGAL cut-cell
  # TU 60 s -> 44 s), and the sanitized build is most of CI's time. What they would catch is
  # covered otherwise: ASan reports a null dereference (SEGV on address 0x0, with its stack);
  # x86-64 loads misaligned data, and Eigen's fixed-size members are aligned by its allocator;
  # pum downcasts its few polymorphic hierarchies (PartitionOfUnity, LocalBasis, WeakForm) only by
  # dynamic_cast, which checks the dynamic type itself.
  # Every other -fsanitize=undefined check stays (signed overflow, shifts, bounds, division by
  # zero, bool/enum loads, unreachable, return, pointer overflow, ...), and none recovers.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr,alignment,null
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 at -O1 with ASan reports -Wmaybe-uninitialized inside libstdc++'s std::function
  # (through std::regex in Catch2's headers): false positives in system headers only.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr,alignment,null)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# SuiteSparse 5.12 on Debian ships no CMake config: find the libraries directly.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(lib cholmod umfpack spqr amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUITESPARSE_LIBRARIES ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
add_library(pum_suitesparse INTERFACE)
target_include_directories(pum_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(pum_suitesparse INTERFACE ${SUITESPARSE_LIBRARIES} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES})

# Python with matplotlib for plots: Debian's interpreter, which has python3-matplotlib.
set(PUM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter with matplotlib")

enable_testing()
add_subdirectory(lib)
add_subdirectory(drivers)
add_subdirectory(tests)
if(PUM_BENCHMARKS AND NOT PUM_SANITIZE)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
