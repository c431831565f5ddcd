find_package(nlohmann_json 3 REQUIRED)
add_executable(qmcrad-preprocess main.cpp distributed.cpp)
target_link_libraries(qmcrad-preprocess PRIVATE qmcrad::solver qmcrad::scene qmcrad::qmc CLI11::CLI11 qmcrad_apps_common
                      nlohmann_json::nlohmann_json qmcrad::warnings)
# MPI (distributed.hpp), when found: without it the tool is one process.
if(QMCRAD_HAVE_MPI)
  target_link_libraries(qmcrad-preprocess PRIVATE MPI::MPI_CXX)
  target_compile_definitions(qmcrad-preprocess PRIVATE QMCRAD_HAVE_MPI=1)
endif()
install(TARGETS qmcrad-preprocess)
