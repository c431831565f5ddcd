add_executable(qmcrad-study main.cpp study.cpp analytic.cpp termination.cpp render_study.cpp refine_study.cpp)
target_compile_definitions(qmcrad-study PRIVATE QMCRAD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(qmcrad-study PRIVATE qmcrad::solver qmcrad::image CLI11::CLI11 qmcrad_apps_common qmcrad::warnings)
install(TARGETS qmcrad-study)
