# The examples of README.md and docs/*.md, run as written (conventions in the script's head):
# every `leme-cli` line of a ```sh block, every ```leme scenario, every ```journal replay.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.examples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/test_doc_examples.py
          $<TARGET_FILE:leme-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.examples PROPERTIES LABELS scenario TIMEOUT 1200
                     ENVIRONMENT "LEME_TEST_TIMEOUT_FACTOR=${LEME_TEST_TIMEOUT_FACTOR}")
