# The Debian package, made from this build tree, unpacked into a scratch root and run there.
add_test(NAME package.installs_into_a_scratch_root_and_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(package.installs_into_a_scratch_root_and_runs PROPERTIES TIMEOUT 600 COST 500)

# What the product's code may not do: run a shell, listen beyond loopback by itself, discover a
# robot, set file modes (test_security.sh says each).
add_test(NAME security.no_shell_no_listeners_no_discovery
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_security.sh ${PROJECT_SOURCE_DIR})
busboy_take_slots()
