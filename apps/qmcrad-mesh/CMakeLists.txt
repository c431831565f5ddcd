find_package(nlohmann_json 3 REQUIRED)
add_executable(qmcrad-mesh main.cpp)
target_link_libraries(qmcrad-mesh PRIVATE qmcrad::scene CLI11::CLI11 qmcrad_apps_common nlohmann_json::nlohmann_json qmcrad::warnings)
install(TARGETS qmcrad-mesh)
