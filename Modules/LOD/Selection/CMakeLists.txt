tfad_module(tfadLOD
  SOURCES src/tfadTransferFunctionContent.cxx src/tfadSignificance.cxx src/tfadPriorityScheme.cxx
    src/tfadOcclusion.cxx src/tfadProjectionVisibility.cxx src/tfadLodSelector.cxx src/tfadSelectionDecoding.cxx
    src/tfadVirtuallyLosslessSearch.cxx src/tfadViewFrame.cxx
  DEPENDS tfadTransferFunction tfadMetrics tfadSidecar tfadRendering)

tfad_module_test(tfadLODTests
  SOURCES test/tfadSignificanceTest.cxx test/tfadPrioritySchemeTest.cxx test/tfadOcclusionTest.cxx test/tfadProjectionVisibilityTest.cxx test/tfadLodSelectorTest.cxx
    test/tfadMultiresolutionVolumeTest.cxx test/tfadVirtuallyLosslessSearchTest.cxx test/tfadViewFrameTest.cxx
  DEPENDS tfadLOD)
