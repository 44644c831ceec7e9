# The payload benchmark's sample layout is parsed from idl/mapcomm.idl; checks the parser and the
# layout without a network (python3 only).
add_test(NAME payload.idl_layout COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/idl_layout.py ${PROJECT_SOURCE_DIR})
# Payload benchmark, short version (bench/payload/run-payload-bench on the tiny scenario with five
# abstractions per framework, captured on lo): checks the byte arithmetic of its output.
# Skipped (exit 77) when tshark / dumpcap is missing or capturing on lo is not permitted.
add_test(NAME payload.bench_arithmetic
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_arithmetic.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(payload.idl_layout PROPERTIES TIMEOUT 60 LABELS payload)
set_tests_properties(payload.bench_arithmetic PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS payload)
