add_subdirectory(cli)
if(TMSARCH_BUILD_UI)
  add_subdirectory(gui)
endif()
