# Command-line behaviour of every app, run on the built binaries:
#  - `--help` prints the usage and exits 0 (MRPT's TCLAP returns from parse() instead of exiting,
#    so an app that ignored parse()'s result went on with empty arguments and failed);
#  - no arguments: the usage error names the missing arguments (--out is required by all four), exits non-zero, and nothing else
#    runs (no second error from the empty values, no display opened by lsm-live).
foreach(app lsm-build lsm-sim lsm-import lsm-live)
  add_test(NAME cli.${app}.help
    COMMAND bash -c "set -o pipefail; out=$(\"$0\" --help 2>&1) || exit 1; grep -q USAGE <<< \"$out\""
            $<TARGET_FILE:${app}>)
  add_test(NAME cli.${app}.missing_arguments
    COMMAND bash -c "out=$(\"$0\" 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && grep -q 'missing required argument(s): .*--out' <<< \"$out\" && ! grep -q 'error: ====' <<< \"$out\""
            $<TARGET_FILE:${app}>)
  set_tests_properties(cli.${app}.help cli.${app}.missing_arguments PROPERTIES LABELS cli TIMEOUT 60)
endforeach()
# A bad value stops TCLAP before the arguments after it: those are given, not missing.
add_test(NAME cli.lsm-sim.bad_value_is_not_a_missing_argument
  COMMAND bash -c "out=$(\"$0\" -n abc -s scene.yaml -o out 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && grep -q 'abc' <<< \"$out\" && ! grep -q 'missing required' <<< \"$out\""
          $<TARGET_FILE:lsm-sim>)
add_test(NAME cli.lsm-live.negative_duration
  COMMAND bash -c "out=$(\"$0\" -c none.ini -o out -d -5 --headless 2>&1); rc=$?; echo \"$out\"; [ $rc -ne 0 ] && grep -q -- '--duration -5: must be >= 0' <<< \"$out\""
          $<TARGET_FILE:lsm-live>)
set_tests_properties(cli.lsm-sim.bad_value_is_not_a_missing_argument cli.lsm-live.negative_duration PROPERTIES LABELS cli TIMEOUT 60)
# --help after a bad value: TCLAP stops at the bad value and never reaches --help; a usage error.
add_test(NAME cli.lsm-sim.help_after_a_bad_value_is_a_usage_error
  COMMAND bash -c "\"$0\" -n abc -s scene.yaml -o out --help > /dev/null 2>&1; [ $? -eq 1 ]" $<TARGET_FILE:lsm-sim>)
set_tests_properties(cli.lsm-sim.help_after_a_bad_value_is_a_usage_error PROPERTIES LABELS cli TIMEOUT 60)
# Every script of scripts/ and .ci/ parses (the long ones, results.sh, rigs.sh, benchmarks.sh, run
# only by hand; a syntax slip there would surface after minutes of simulation).
add_test(NAME cli.scripts_parse
  COMMAND bash -c "rc=0; for f in \"$0\"/scripts/*.sh \"$0\"/.ci/run; do bash -n \"$f\" || { echo \"syntax error: $f\"; rc=1; }; done; exit $rc"
          ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.scripts_parse PROPERTIES LABELS cli TIMEOUT 60)
