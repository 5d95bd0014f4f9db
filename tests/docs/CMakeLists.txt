# The docs stand alone: no file refers to the design notes the project grew from or to a path
# outside the repository (tests/docs/check_standalone.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_standalone
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_standalone.py
          ${PROJECT_SOURCE_DIR})

# Docs that match the code (issue 29): every citation of an error row is checked against the
# table's text, every `function()` named and every source file cited exists, no table is cut by a
# blank line.
add_test(NAME docs_error_citations
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_error_citations.py
          ${PROJECT_SOURCE_DIR})
add_test(NAME docs_names
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_names.py
          ${PROJECT_SOURCE_DIR})
# docs/design.md's architecture diagram against the CMake files: every target named, every link
# between two of the project's targets shown.
add_test(NAME docs_architecture
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py
          ${PROJECT_SOURCE_DIR})
# The walk-through outputs of docs/writing-a-plugin.md against runs of the built tuner (its
# transcripts and plugin listings); `tools/doc_walkthroughs --build BUILD --write` regenerates them.
add_test(NAME docs_walkthroughs
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/doc_walkthroughs
          --build ${CMAKE_BINARY_DIR})
