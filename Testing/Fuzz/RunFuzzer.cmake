# Runs the sequence file fuzzer from a fresh seed corpus (ctest: emtrust_sequence_fuzz).
# Arguments: FUZZER, SEEDER (the two programs), WORK_DIR, RUNS, MAX_SECONDS.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/corpus")
execute_process(COMMAND "${SEEDER}" "${WORK_DIR}/corpus" RESULT_VARIABLE seeded)
if(NOT seeded EQUAL 0)
  message(FATAL_ERROR "seed corpus generation failed: ${seeded}")
endif()
# -max_len keeps a single input's work small (a compressed payload of 4 kB inflates to at most
# 4 MB); -timeout catches hangs; -max_total_time bounds the test when the machine is slow.
execute_process(
  COMMAND "${FUZZER}" -runs=${RUNS} -max_len=4096 -timeout=10 -rss_limit_mb=2048
          -max_total_time=${MAX_SECONDS} -print_final_stats=1
          "-artifact_prefix=${WORK_DIR}/" "${WORK_DIR}/corpus"
  RESULT_VARIABLE fuzzed)
if(NOT fuzzed EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a problem (exit ${fuzzed}); the input is in ${WORK_DIR}")
endif()
