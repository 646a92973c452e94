# Recordings: an MCAP writer and reader after the published specification (there is no MCAP
# library in Debian), compressed with Debian's libzstd; CRCs with zlib. No middleware.
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
vfleet_library(vfleet_record SOURCES mcap_writer.cpp mcap_reader.cpp DEPS vfleet_core)
target_link_libraries(vfleet_record PRIVATE ZLIB::ZLIB PkgConfig::ZSTD)
