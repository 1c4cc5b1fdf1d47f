# The command-line tool: its report with nlohmann-json, its command line with CLI11 (Debian's
# nlohmann-json3-dev and libcli11-dev, header-only).
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
add_executable(penner_parameterize penner_parameterize.cpp)
target_link_libraries(penner_parameterize PRIVATE ${PENNER_LIBRARY} Penner_parameterization_warnings
                      nlohmann_json::nlohmann_json CLI11::CLI11)
install(TARGETS penner_parameterize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
