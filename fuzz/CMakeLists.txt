# libFuzzer targets for every parser of untrusted input (docs/quality.md): the scenario loader,
# the IDL schema parser, the CDR decoder and the MCAP reader. Built only with TECS_FUZZ=ON and
# clang (scripts/quality.sh makes build-fuzz); every library is then instrumented for coverage
# with AddressSanitizer and UndefinedBehaviorSanitizer (top-level CMakeLists.txt).
function(tecs_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(APPEND TECS_FUZZERS ${name})
  set(TECS_FUZZERS ${TECS_FUZZERS} PARENT_SCOPE)
endfunction()

tecs_add_fuzzer(scenario_fuzz tecs::core)
tecs_add_fuzzer(idl_schema_fuzz tecs::cdr)
tecs_add_fuzzer(cdr_decoder_fuzz tecs::cdr)
tecs_add_fuzzer(mcap_reader_fuzz tecs::recording)
add_custom_target(fuzzers DEPENDS ${TECS_FUZZERS})

# The seeds of the CDR decoder and the MCAP reader, from a real recording (make_corpus.sh).
add_executable(corpus_tool corpus_tool.cpp)
target_link_libraries(corpus_tool PRIVATE tecs::recording tecs::cdr)
target_compile_definitions(corpus_tool PRIVATE TECS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
