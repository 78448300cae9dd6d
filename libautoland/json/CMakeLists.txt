# autoland::json: reading JSON files with format and version checks (nlohmann-json); not onboard.
find_package(nlohmann_json 3 REQUIRED)
autoland_add_library(json READER SOURCES src/json_file.cpp)
target_link_libraries(autoland_json PUBLIC autoland::base nlohmann_json::nlohmann_json)
