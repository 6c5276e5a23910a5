# Tests of lgmd_io (added with io/).
lgmd_add_test(io_format_tests SOURCES record_format_test.cpp params_file_test.cpp LIBS lgmd_io)
