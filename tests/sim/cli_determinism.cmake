# bbx-sim end to end: same seed -> byte-identical files; another seed -> same truth, other samples.
# Invoked by ctest with -DSIM=<bbx-sim> -DSCENARIO=<json> -DOUT=<dir>.
file(MAKE_DIRECTORY ${OUT})
foreach(run a:42 b:42 c:43)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 tag)
  list(GET parts 1 seed)
  execute_process(COMMAND ${SIM} ${SCENARIO} --seed ${seed} --truth ${OUT}/${tag}.truth.csv
                          --samples ${OUT}/${tag}.samples.csv --nmea ${OUT}/${tag}.nmea
                          --dump ${OUT}/${tag}.dump.txt
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bbx-sim failed (${rc}) for seed ${seed}")
  endif()
endforeach()
foreach(kind truth.csv samples.csv nmea dump.txt)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a.${kind} ${OUT}/b.${kind} RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "same seed gave different ${kind}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a.truth.csv ${OUT}/c.truth.csv RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "another seed changed the truth")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a.samples.csv ${OUT}/c.samples.csv RESULT_VARIABLE same)
if(same EQUAL 0)
  message(FATAL_ERROR "another seed did not change the samples")
endif()
execute_process(COMMAND ${SIM} ${SCENARIO}.missing --truth ${OUT}/x.csv --samples ${OUT}/y.csv
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "missing scenario should exit 3 (unreadable input), got ${rc}")
endif()
