# Runtime options for the ASan + UBSan build (ILLUM_SANITIZE=ON) and the fuzzers;
# sourced by .ci/run. Every check stays on: errors abort the test that hit them.
#
# ASan: LeakSanitizer on; a report fails the process (exit code 1 by default).
# UBSan: -fno-sanitize-recover=undefined already makes any UB fatal; print its stack.
# Suppressions (lsan.supp, next to this file) are for leak reports that come from the
# uninstrumented system libraries (Embree, TBB, OpenImageIO), each with why.
sanitizers_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$sanitizers_dir/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
