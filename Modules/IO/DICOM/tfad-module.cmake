tfad_module_declaration(tfadDICOM
  DESCRIPTION "DICOM series: scanning, slice stacks, reading into any buffer, writing, phantom series"
  DEPENDS tfadCommon tfadPhantoms
  TEST_DEPENDS tfadITKBridge)
