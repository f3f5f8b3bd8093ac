tfad_module_declaration(tfadEntropy
  DESCRIPTION "rANS entropy coding of wavelet coefficients")
