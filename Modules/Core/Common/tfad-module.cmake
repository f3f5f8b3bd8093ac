tfad_module_declaration(tfadCommon
  DESCRIPTION "The vocabulary (levels, blocks), geometry, volumes, the thread pool, atomic files, sRGB")
