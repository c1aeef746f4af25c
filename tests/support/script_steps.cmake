# Helpers shared by the ctest scripts run with `cmake -P` (tests/install/*.cmake,
# tests/codegen/export_sil.cmake):
#   require_script_arguments(<script> <VAR>...)  FATAL_ERROR "<script>: -D<VAR>=... is
#                                                 required" for the first one not defined
#   run_step(<what> <command> <args>...)          runs the command; a non-zero exit is a
#                                                 FATAL_ERROR with its exit code, stdout and
#                                                 stderr; else its stdout is in step_output
function(require_script_arguments script)
  foreach(var IN LISTS ARGN)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "${script}: -D${var}=... is required")
    endif()
  endforeach()
endfunction()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()
