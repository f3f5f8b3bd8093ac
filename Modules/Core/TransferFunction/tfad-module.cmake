tfad_module_declaration(tfadTransferFunction
  DESCRIPTION "Transfer functions and appearance (the TF file)"
  DEPENDS tfadCommon)
