tfad_module_declaration(tfadSceneDescription
  DESCRIPTION "The scene file: camera, render and LOD settings, typed and validated"
  DEPENDS tfadLevelSelection tfadRayCasting tfadRemote)
