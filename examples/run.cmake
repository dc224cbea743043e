# The examples as a user runs them (examples/README.md): installs this build into a scratch prefix, builds
# examples/ against it as a project of its own, then check_examples.py runs the installed CLI on the plugins.
# Arguments: -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DPYTHON=
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix" COMMAND_ERROR_IS_FATAL ANY
                OUTPUT_QUIET)
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release COMMAND_ERROR_IS_FATAL ANY
                        OUTPUT_QUIET)
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" COMMAND_ERROR_IS_FATAL ANY OUTPUT_QUIET)
execute_process(COMMAND "${PYTHON}" "${SOURCE_DIR}/check_examples.py" --cli "${WORK_DIR}/prefix/bin/strapbench"
                        --plugins "${WORK_DIR}/build" --work "${WORK_DIR}" COMMAND_ERROR_IS_FATAL ANY)
