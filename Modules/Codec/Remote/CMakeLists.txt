tfad_module(
  SOURCES
    src/tfadRangeCache.cxx
    src/tfadHttpRanges.cxx
    src/tfadHttpSource.cxx
    src/tfadSidecarLocation.cxx
  PRIVATE_LIBRARIES CURL::libcurl)

find_program(TFAD_NGINX nginx PATHS /usr/sbin NO_DEFAULT_PATH)
tfad_module_test(
  SOURCES
    test/tfadRangeCacheTest.cxx
    test/tfadHttpRangesTest.cxx
    test/tfadHttpSourceTest.cxx
    test/tfadHttpStatusTest.cxx)
if(TARGET tfadRemoteTests)
  # The server the tests start: scripts/setup.sh installs it; a missing one fails the tests.
  target_compile_definitions(tfadRemoteTests PRIVATE TFAD_NGINX="${TFAD_NGINX}")
endif()
