# Functions that fit on a screen, checked on the source tree with Universal Ctags (tfad_function_lengths.py).
if(TFAD_BUILD_TESTING)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME Style.FunctionsFitInEightyLinesOrShrink
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tfad_function_lengths.py ${PROJECT_SOURCE_DIR})
  add_test(NAME Style.TheLengthCheckFindsEachKindOfBreach
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tfad_function_lengths.py --self-test)
endif()
