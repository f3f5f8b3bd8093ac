# The example consumer, built and run as a test against an install of this build: the
# "use TFAD from your ITK application" path exactly as a user takes it.
add_test(NAME Examples.ReadSelectRenderBuildsAgainstTheInstallAndRenders
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DEXAMPLE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/ReadSelectRender
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/Examples
                 -DTFAD=$<TARGET_FILE:tfad>
                 -DTF=${PROJECT_SOURCE_DIR}/ExampleData/TransferFunctions/abdomen.json
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/RunExampleConsumer.cmake)
set_tests_properties(Examples.ReadSelectRenderBuildsAgainstTheInstallAndRenders PROPERTIES TIMEOUT 900)
