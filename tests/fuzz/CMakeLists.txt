# The namelist reader's libFuzzer target (clang only: -fsanitize=fuzzer), under ASan and UBSan.
# .ci/run runs it for a minute from the seed corpus of examples/decks and the crash regressions.
add_executable(namelist_reader_fuzz namelist_reader.fuzz.cpp)
target_link_libraries(namelist_reader_fuzz PRIVATE post::post post_project_options)
target_compile_options(namelist_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(namelist_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_include_directories(namelist_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests)
