# Sourced by the scripts that run the sanitizer build's tests.
# new_delete_type_mismatch=0: Debian's Fast DDS 2.9.1 deletes its own statistics writers and readers through a
# base of another size (RTPSWriter::~RTPSWriter, StatisticsWriterImpl); that is inside libfastrtps, not here,
# and every other ASan check stays on.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
