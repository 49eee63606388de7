# SPDX-License-Identifier: MIT
# Runs the generator on MASK and expects exit status 1, EXPECTED in its message, and no table.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${GENERATOR}" --out "${OUT}" --mask "${MASK}" --name bad --namespace rejected --degree 1
                RESULT_VARIABLE result ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT result EQUAL 1)
  message(FATAL_ERROR "expected exit status 1, got ${result}\n${out}${err}")
endif()
string(FIND "${err}" "${EXPECTED}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the message does not say \"${EXPECTED}\":\n${err}")
endif()
file(GLOB written "${OUT}/*")
if(written)
  message(FATAL_ERROR "a rejected mask still wrote: ${written}")
endif()
message(STATUS "rejected as expected: ${err}")
