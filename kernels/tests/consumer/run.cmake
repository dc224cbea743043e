# Installs this build into a scratch prefix, then configures, builds and runs the consumer project against it:
# its own main.cpp, and the README's batch-engine example, cut from README.md so that the README stays true.
# Arguments: -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DREADME=
file(REMOVE_RECURSE "${WORK_DIR}")
file(READ "${README}" readme)
string(FIND "${readme}" "## Many vehicles at once" section)
string(SUBSTRING "${readme}" ${section} -1 readme)
string(FIND "${readme}" "```cpp\n" begin)
string(FIND "${readme}" "\n```\n" end)
if(section EQUAL -1 OR begin EQUAL -1 OR end LESS begin)
  message(FATAL_ERROR "README.md: no C++ example under '## Many vehicles at once'")
endif()
math(EXPR begin "${begin} + 7")
math(EXPR length "${end} - ${begin} + 1")
string(SUBSTRING "${readme}" ${begin} ${length} example)
file(COPY "${SOURCE_DIR}/" DESTINATION "${WORK_DIR}/src")
file(WRITE "${WORK_DIR}/src/readme_example.cpp" "${example}")

execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix" COMMAND_ERROR_IS_FATAL ANY
                OUTPUT_QUIET)
execute_process(COMMAND ${CMAKE_COMMAND} -S "${WORK_DIR}/src" -B "${WORK_DIR}/build" -G Ninja
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" COMMAND_ERROR_IS_FATAL ANY OUTPUT_QUIET)
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" COMMAND_ERROR_IS_FATAL ANY OUTPUT_QUIET)
execute_process(COMMAND "${WORK_DIR}/build/consumer" COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND "${WORK_DIR}/build/readme_example" COMMAND_ERROR_IS_FATAL ANY)
