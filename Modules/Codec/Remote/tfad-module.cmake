tfad_module_declaration(tfadRemote
  DESCRIPTION "Reading a sidecar over HTTP(S) by byte ranges, with a range cache"
  DEPENDS tfadSidecar
  TEST_DEPENDS tfadLevelSelection)
