tfad_module_declaration(tfadWavelet
  DESCRIPTION "The integer 5/3 lifting wavelet on 16^3 blocks"
  DEPENDS tfadCommon)
