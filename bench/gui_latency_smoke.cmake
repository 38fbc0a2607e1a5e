# The smoke test of gui_latency_bench: a quick run on a short demo must exit 0
# and print every row of the table (a figure or why there is none). Timings
# are not looked at: speed is measured, never asserted.
#   cmake -DBENCH=<gui_latency_bench> [-DRUNNER="xvfb-run;-a;..."] -P gui_latency_smoke.cmake
if(NOT BENCH)
  message(FATAL_ERROR "gui_latency_smoke: pass -DBENCH=<gui_latency_bench>")
endif()
execute_process(COMMAND ${BENCH} --list-rows
                RESULT_VARIABLE status OUTPUT_VARIABLE rows)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gui_latency_bench --list-rows exited with ${status}")
endif()
execute_process(COMMAND ${RUNNER} ${BENCH} --frames 30 --quick --scrub-ms 300
                RESULT_VARIABLE status OUTPUT_VARIABLE table ERROR_VARIABLE log)
message("${table}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gui_latency_bench exited with ${status}:\n${log}")
endif()
string(REPLACE "\n" ";" rows "${rows}")
set(missing 0)
foreach(row IN LISTS rows)
  if(row STREQUAL "")
    continue()
  endif()
  string(FIND "${table}" "| ${row} | " at)
  if(at EQUAL -1)
    message("missing row: ${row}")
    math(EXPR missing "${missing} + 1")
  endif()
endforeach()
string(FIND "${table}" "(not measured)" unmeasured)
if(missing GREATER 0 OR NOT unmeasured EQUAL -1)
  message(FATAL_ERROR "gui_latency_bench: ${missing} row(s) missing or not measured:\n${log}")
endif()
