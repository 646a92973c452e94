# vfleet-view: the fleet's live chart in a web page (cpp-httplib from Debian; the page's files
# in web/, d3 from npm there).
vfleet_library(vfleet_view SOURCES fleet_picture.cpp picture_sources.cpp view_server.cpp
               DEPS vfleet_boat_node vfleet_mission vfleet_field vfleet_scenario vfleet_record vfleet_transport
                    vfleet_msgs vfleet_service_support nlohmann_json::nlohmann_json PkgConfig::HTTPLIB Threads::Threads)
vfleet_executable(vfleet-view SOURCES main.cpp DEPS vfleet_view vfleet_service_support CLI11::CLI11)
target_compile_definitions(vfleet-view PRIVATE VFLEET_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
