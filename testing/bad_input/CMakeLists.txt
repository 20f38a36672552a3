# The catalogue of broken input files (written by make_cases.py): one test a file, each
# asserting exit code 2 and its exact "file:line:column: message".
if(NOT TARGET human)
  return()
endif()
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/names.txt names_in_file)
set(names)
foreach(name IN LISTS names_in_file)
  add_test(NAME bad_input.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:human>
      ${HUMAN_DATA_DIR}/default.json ${HUMAN_DATA_DIR}/motion/walk_cmu.bvh
      ${CMAKE_CURRENT_BINARY_DIR}/out ${name})
  list(APPEND names bad_input.${name})
endforeach()
set_tests_properties(${names} PROPERTIES TIMEOUT 20 LABELS "bad_input")
