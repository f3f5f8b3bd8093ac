# One-way layers and ITK only in the bridge, checked on the source tree (tfad_layering.py).
if(TFAD_BUILD_TESTING)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME Layering.ModulesDependOneWayAndOnlyTheBridgeIncludesITK
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tfad_layering.py ${PROJECT_SOURCE_DIR})
  add_test(NAME Layering.TheCheckFindsEachKindOfBreach
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tfad_layering.py --self-test)
endif()
