tfad_module(
  SOURCES src/tfadEqualDeltaE.cxx src/tfadExperiment.cxx src/tfadExperimentReport.cxx src/tfadReportHtml.cxx src/tfadReportParts.cxx src/tfadReportSections.cxx
    src/tfadSvgPlot.cxx src/tfadPaperTables.cxx)

find_package(PNG REQUIRED) # the browser test reads Chromium's screenshot
tfad_module_test(
  SOURCES test/tfadEqualDeltaETest.cxx test/tfadExperimentTest.cxx test/tfadSvgPlotTest.cxx test/tfadReportBrowserTest.cxx
  LIBRARIES PNG::PNG)
