# The pum command-line driver (pum run / pum study). Built once the io module exists.
file(GLOB driver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(driver_sources)
  add_executable(pum ${driver_sources})
  target_link_libraries(pum PRIVATE pum_io)
  target_compile_definitions(pum PRIVATE PUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PUM_PYTHON="${PUM_PYTHON}")
endif()
