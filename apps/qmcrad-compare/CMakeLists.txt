find_package(nlohmann_json 3 REQUIRED)
add_executable(qmcrad-compare main.cpp)
target_link_libraries(qmcrad-compare PRIVATE qmcrad::solver qmcrad::image CLI11::CLI11 qmcrad_apps_common nlohmann_json::nlohmann_json qmcrad::warnings)
install(TARGETS qmcrad-compare)
