# Flags of the fuzz build (ELASTON_FUZZ, top CMakeLists.txt): every library the fuzz targets link is built
# with libFuzzer's coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer, so a
# sanitizer report anywhere in our code fails the run; the fuzz targets themselves add -fsanitize=fuzzer
# (libFuzzer's main) in tests/fuzz/CMakeLists.txt. libFuzzer comes with clang only.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ELASTON_FUZZ needs clang and clang++ (libFuzzer): configure with the preset 'fuzz' "
                      "(CMAKE_CXX_COMPILER=clang++, CMAKE_C_COMPILER=clang), got ${CMAKE_CXX_COMPILER_ID}")
endif()
set(ELASTON_SANITIZERS address,undefined)
add_compile_options(-fsanitize=fuzzer-no-link,${ELASTON_SANITIZERS} -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=${ELASTON_SANITIZERS})
