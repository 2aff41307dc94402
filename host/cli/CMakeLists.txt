# cli/: command-line helpers of the hosted programs (hri, hri-armsim, hri-executor-loopback, the
# training tools): flag parsing with exit code 2, range validators that refuse NaN, output-path
# checks, the guarded main. Header-only; std::string, exceptions and CLI11, so not in common/
# (which is heap-free for the firmware). Added from the top level for every hosted build, also
# the cross ones that build hil/'s programs.
find_package(CLI11 REQUIRED)
add_library(hri_cli INTERFACE)
target_include_directories(hri_cli INTERFACE ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(hri_cli INTERFACE CLI11::CLI11)
