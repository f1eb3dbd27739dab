add_executable(tmsarch main.cpp)
target_link_libraries(tmsarch PRIVATE tmsarch_ui tmsarch_warnings)
target_compile_definitions(tmsarch PRIVATE TMSARCH_VERSION="${PROJECT_VERSION}")
install(TARGETS tmsarch RUNTIME DESTINATION bin)
