# jam_library(NAME SOURCES file... LINKS target...): the static library jam_NAME, known as
# jam::NAME, with the calling folder on its public include path and PUBLIC links to LINKS.
function(jam_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINKS")
  add_library(jam_${name} ${arg_SOURCES})
  add_library(jam::${name} ALIAS jam_${name})
  target_include_directories(jam_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(jam_${name} PUBLIC ${arg_LINKS})
endfunction()
