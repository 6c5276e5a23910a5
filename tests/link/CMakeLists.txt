# Tests of lgmd_link (frame protocol, decoder, MAVLink) and lgmd_link_host (pty, UDP, CLI).
lgmd_add_test(link_tests
  SOURCES crc_test.cpp protocol_test.cpp decoder_test.cpp param_service_test.cpp mavlink_test.cpp doc_test.cpp
  LIBS lgmd_link)

if(LGMD_HOST_TOOLS)
  lgmd_add_test(link_host_tests SOURCES serial_test.cpp LIBS lgmd_link_host util)
endif()
