tfad_module(
  SOURCES src/tfadTransferFunctionContent.cxx src/tfadSignificance.cxx src/tfadPriorityScheme.cxx
    src/tfadOcclusion.cxx src/tfadProjectionVisibility.cxx src/tfadLodSelector.cxx src/tfadSelectionDecoding.cxx
    src/tfadVirtuallyLosslessSearch.cxx src/tfadViewFrame.cxx)

tfad_module_test(
  SOURCES test/tfadSignificanceTest.cxx test/tfadPrioritySchemeTest.cxx test/tfadOcclusionTest.cxx test/tfadProjectionVisibilityTest.cxx test/tfadLodSelectorTest.cxx
    test/tfadMultiresolutionVolumeTest.cxx test/tfadVirtuallyLosslessSearchTest.cxx test/tfadViewFrameTest.cxx
    test/tfadFastStateErrorsTest.cxx)

# DeltaEAt's and AddWeightedDeltaENear's sqrt vectorises only without errno (its argument, a sum of squares,
# is never negative), the latter's floor only without trapping math (no code reads the FP
# exception flags); and their AVX-512 clones would fuse multiplies and adds (AVX-512F has FMA), rounding
# otherwise than the scalar ΔE.
set_source_files_properties(src/tfadTransferFunctionContent.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
