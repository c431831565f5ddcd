add_executable(qmcrad-seq main.cpp)
target_link_libraries(qmcrad-seq PRIVATE qmcrad::qmc CLI11::CLI11 qmcrad_apps_common qmcrad::warnings)
install(TARGETS qmcrad-seq)
