tfad_module(tfadExperiment
  SOURCES src/tfadEqualDeltaE.cxx src/tfadExperiment.cxx src/tfadExperimentReport.cxx src/tfadReportHtml.cxx src/tfadReportParts.cxx src/tfadReportSections.cxx
    src/tfadSvgPlot.cxx src/tfadPaperTables.cxx
  DEPENDS tfadScene tfadIOImages)

tfad_module_test(tfadExperimentTests
  SOURCES test/tfadEqualDeltaETest.cxx test/tfadExperimentTest.cxx test/tfadSvgPlotTest.cxx test/tfadReportBrowserTest.cxx
  DEPENDS tfadExperiment tfadIODICOM)
if(TARGET tfadExperimentTests)
  target_compile_definitions(tfadExperimentTests PRIVATE TFAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  find_package(PNG REQUIRED) # the browser test reads Chromium's screenshot
  target_link_libraries(tfadExperimentTests PRIVATE PNG::PNG)
endif()
