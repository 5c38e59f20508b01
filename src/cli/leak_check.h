#pragma once
// LeakSanitizer's check, run before the process exits rather than while it exits.
//
// Under AddressSanitizer the leak check runs at exit, after the static destructors, while the
// threads of the libraries glint loads are ending: the TBB workers, OpenBLAS's server thread and
// log4cplus's threads (loaded with OpenImageIO) and OpenImageIO's pool. LSan stops the world with
// a ptrace tracer that reads every thread's stack and TLS, and a thread being torn down under it
// can crash the tracer ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal
// error", exit 1): an intermittent failure known upstream (google/sanitizers#1170, #1353) that
// failed two CI runs here in a plain PNG render. Checking as main returns, when those threads are
// alive and idle, finds the same leaks (everything glint allocated and lost is lost by then) and,
// once done, LSan skips its exit-time check ("__lsan_do_leak_check", sanitizer/lsan_interface.h).
// Without a sanitizer this is nothing. The tracer has a second, independent fault, in how it
// finds dynamic TLS blocks; `tools/dev asan` turns that scan off (intercept_tls_get_addr=0) and
// says why.

#if defined(__SANITIZE_ADDRESS__)
#define GLINT_LEAK_CHECK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLINT_LEAK_CHECK 1
#endif
#endif

#ifdef GLINT_LEAK_CHECK
#include <sanitizer/lsan_interface.h>
#endif

namespace glint::cli {

inline void check_leaks_before_exit() {
#ifdef GLINT_LEAK_CHECK
    __lsan_do_leak_check(); // does nothing when leak detection is off (detect_leaks=0)
#endif
}

} // namespace glint::cli
