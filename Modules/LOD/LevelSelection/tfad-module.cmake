tfad_module_declaration(tfadLevelSelection
  DESCRIPTION "TF content, significance, priority schemes, occlusion, the selection session and partial decoding"
  DEPENDS tfadTransferFunction tfadImageQuality tfadSidecar tfadRayCasting)
