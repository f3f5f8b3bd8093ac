tfad_module_declaration(tfadPhantoms
  DESCRIPTION "Synthetic CT phantoms with analytic references"
  DEPENDS tfadCommon)
