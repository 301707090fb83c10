add_executable(jambench jambench.cpp)
target_link_libraries(jambench PRIVATE jam::core CLI11::CLI11 nlohmann_json::nlohmann_json)
