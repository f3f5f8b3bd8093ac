tfad_module_declaration(tfadEntropy INTERNAL
  DESCRIPTION "rANS entropy coding of wavelet coefficients (the codec's own: its headers are not installed)")
