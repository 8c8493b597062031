# The sanitizer run-time options of scripts/sanitize.sh and of ctest in an FPAS_SANITIZE build
# (CMake reads these three lines; docs/hardening.md). Sourced with FPAS_ROOT set to the checkout.
# Any report fails: ASan stops at the first error, UBSan (built -fno-sanitize-recover) aborts with a
# stack, LeakSanitizer reports leaks at exit except the third-party ones in lsan.supp.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_init_order=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=${FPAS_ROOT}/tools/sanitizers/lsan.supp:print_suppressions=0"
