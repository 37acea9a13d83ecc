# Fails when docs/variables.md differs from what `post variables --markdown` prints now.
# Arguments: -DPROGRAM=<post> -DPAGE=<docs/variables.md> -DOUTPUT=<scratch file>
execute_process(COMMAND ${PROGRAM} variables --markdown OUTPUT_FILE ${OUTPUT} RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "post variables --markdown failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUTPUT} ${PAGE} RESULT_VARIABLE different)
if(different)
  message(FATAL_ERROR "${PAGE} is not what the code lists; regenerate it: post variables --markdown > docs/variables.md")
endif()
