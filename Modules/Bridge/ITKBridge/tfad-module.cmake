tfad_module_declaration(tfadITKBridge
  DESCRIPTION "Everything of TFAD that speaks ITK: TFADImageIO, the filters, the DICOM series reader"
  DEPENDS tfadLevelSelection tfadRayCasting tfadSidecar tfadRemote tfadDICOM
  TEST_DEPENDS tfadImageQuality)
