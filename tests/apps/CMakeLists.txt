# End-to-end tests of the lgmd CLI: they run build/bin/lgmd as a user would.
lgmd_add_test(cli_tests SOURCES detect_cli_test.cpp golden_test.cpp LIBS lgmd_io)
add_dependencies(cli_tests lgmd)
