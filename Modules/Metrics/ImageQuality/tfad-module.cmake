tfad_module_declaration(tfadImageQuality
  DESCRIPTION "CIELUV, Delta E, Delta E RMS, Delta E6, PSNR")
