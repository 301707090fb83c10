# Writes OUTPUT from INPUT with JAM_GIT_REVISION set to the source's git revision; run at every
# build (cmake -P), it rewrites OUTPUT only when the text changes, so a build without a new
# commit recompiles nothing.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=7
                OUTPUT_VARIABLE JAM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR JAM_GIT_REVISION STREQUAL "")
  set(JAM_GIT_REVISION "unknown")
endif()
configure_file("${INPUT}" "${OUTPUT}.new" @ONLY)
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
