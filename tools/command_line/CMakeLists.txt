# The parser of the `foisph` command line (CLI11): one parser with a
# subcommand per command, shared value checks and one way of reporting bad
# input. The command libraries (verify, fragments) and `foisph` register
# their subcommands on it.
find_package(CLI11 CONFIG REQUIRED)
add_library(foisph_command_line command_line.cpp)
target_include_directories(foisph_command_line PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(foisph_command_line PUBLIC CLI11::CLI11)
