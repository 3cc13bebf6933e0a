# gotiga_cli: the command framework (options, exit codes, logging, output).
gotiga_module(cli DEPENDS gotiga::models gotiga::importers gotiga::exporters gotiga::golog gotiga::mtl2ta
                           gotiga::solver gotiga::synthesis gotiga::report Boost::program_options spdlog::spdlog)

# The executable compiles the subcommands directly (not through a static
# library) so that their self-registration objects are always linked in.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(gotiga ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${command_sources})
target_link_libraries(gotiga PRIVATE gotiga::cli gotiga::importers gotiga::exporters
                                     gotiga::golog gotiga::mtl2ta gotiga::solver gotiga::synthesis gotiga::report gotiga_warnings)
target_compile_definitions(gotiga PRIVATE GOTIGA_VERSION="${PROJECT_VERSION}")
set_target_properties(gotiga PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
