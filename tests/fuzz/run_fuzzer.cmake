# One bounded libFuzzer run (a CTest entry, tests/fuzz/CMakeLists.txt): FUZZER from the committed seeds
# SEEDS (read only: new inputs go to WORK/corpus, emptied first so that every run starts alike): RUNS
# inputs with seed 1, at most SECONDS seconds (RUNS 0: every input of SEEDS once, no mutation). REPLAY (optional): a folder whose
# inputs are run once each, before and apart from the mutation (inputs that must keep passing but are not
# mutated). Fails on any crash, sanitizer report, leak, out-of-memory or an input running longer than 10 s
# (a hang); the input is then in WORK/artifacts/. The full log is WORK/fuzz.log (the replay's WORK/replay.log).
file(REMOVE_RECURSE ${WORK}/corpus ${WORK}/replay ${WORK}/artifacts)
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/replay ${WORK}/artifacts)
# The scratch files of the targets (fuzz_support.h) go to a RAM disk when there is one: analyze fsyncs.
if(IS_DIRECTORY /dev/shm AND NOT DEFINED ENV{TMPDIR})
  set(ENV{TMPDIR} /dev/shm)
endif()
if(REPLAY)
  execute_process(
    COMMAND ${FUZZER} -runs=0 -timeout=10 -rss_limit_mb=2048 -max_len=${MAX_LEN}
            -artifact_prefix=${WORK}/artifacts/ ${WORK}/replay ${REPLAY}
    RESULT_VARIABLE rc
    OUTPUT_VARIABLE log
    ERROR_VARIABLE log)
  file(WRITE ${WORK}/replay.log "${log}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${FUZZER} failed on an input of ${REPLAY} (exit ${rc}); see ${WORK}/replay.log\n${log}")
  endif()
  string(REGEX MATCH "INFO: seed corpus: files: [0-9]+" files "${log}")
  message("replayed ${REPLAY}: ${files}")
endif()
set(budget -runs=${RUNS} -max_total_time=${SECONDS})
if(RUNS EQUAL 0)
  set(budget -runs=0)  # the corpus only, each input once
endif()
execute_process(
  COMMAND ${FUZZER} -seed=1 ${budget} -timeout=10 -rss_limit_mb=2048 -max_len=${MAX_LEN}
          -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus ${SEEDS}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE log
  ERROR_VARIABLE log)
file(WRITE ${WORK}/fuzz.log "${log}")
# As a list of lines (a CMake list: no ';', and no '[' that would hide the separators up to its ']').
string(REPLACE ";" "," log "${log}")
string(REPLACE "[" "(" log "${log}")
string(REPLACE "]" ")" log "${log}")
string(REPLACE "\n" ";" lines "${log}")
# The run's figures (libFuzzer's final statistics) and, on failure, the report.
foreach(line IN LISTS lines)
  if(line MATCHES "^(Done |stat::|INFO: seed corpus|==[0-9]+==|SUMMARY|.*runtime error|artifact_prefix|Test unit written|fuzz property)")
    message("${line}")
  endif()
endforeach()
if(NOT rc EQUAL 0)
  list(LENGTH lines n)
  math(EXPR from "${n} - 60")
  if(from LESS 0)
    set(from 0)
  endif()
  list(SUBLIST lines ${from} 60 tail)
  list(JOIN tail "\n" tail)
  message(FATAL_ERROR "${FUZZER} failed (exit ${rc}); the input is in ${WORK}/artifacts/\n${tail}")
endif()
