add_executable(jambench jambench.cpp)
target_link_libraries(jambench PRIVATE jam::core jam::cli nlohmann_json::nlohmann_json)
