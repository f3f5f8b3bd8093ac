tfad_module_declaration(tfadSidecar
  DESCRIPTION "Block meta-data, block coding, the sidecar container: writer, reader, byte sources"
  DEPENDS tfadCommon tfadWavelet
  PRIVATE_DEPENDS tfadEntropy)
