tfad_module_declaration(tfadImageFiles
  DESCRIPTION "Rendered images as OpenEXR (float RGBA) and PNG (sRGB)"
  DEPENDS tfadCommon)
