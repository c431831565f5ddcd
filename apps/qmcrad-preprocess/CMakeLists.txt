find_package(nlohmann_json 3 REQUIRED)
add_executable(qmcrad-preprocess main.cpp)
target_link_libraries(qmcrad-preprocess PRIVATE qmcrad::solver qmcrad::scene qmcrad::qmc CLI11::CLI11 qmcrad_apps_common
                      nlohmann_json::nlohmann_json qmcrad::warnings)
install(TARGETS qmcrad-preprocess)
