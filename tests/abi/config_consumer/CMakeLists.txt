# A fresh project that finds an installed libchute_config with find_package(chute CONFIG) only.
cmake_minimum_required(VERSION 3.16)
project(chute_config_consumer LANGUAGES C)
find_package(chute 1.0 CONFIG REQUIRED)
if(NOT TARGET chute::chute_config)
  message(FATAL_ERROR "find_package(chute) did not define chute::chute_config")
endif()
add_executable(config_consumer ${CMAKE_CURRENT_SOURCE_DIR}/config_consumer.c)
target_link_libraries(config_consumer PRIVATE chute::chute_config)
