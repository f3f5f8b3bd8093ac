tfad_module_declaration(tfadExperiment INTERNAL
  DESCRIPTION "The experiment of tfad experiment: runs, equal-Delta-E tables, the HTML report"
  DEPENDS tfadSceneDescription tfadImageFiles
  TEST_DEPENDS tfadITKBridge)
