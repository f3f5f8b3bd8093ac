tfad_module_declaration(tfadRayCasting
  DESCRIPTION "Camera, classification, the ray caster and interblock sampling"
  DEPENDS tfadCommon tfadTransferFunction
  TEST_DEPENDS tfadImageQuality)
