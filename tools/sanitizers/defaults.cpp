// The sanitizers' run-time options, built into every program and test of an SF_SANITIZE=ON
// build (the top CMakeLists.txt links this file into each), so that a test binary, a chapter
// program a CLI test starts, or one run by hand from build-sanitize/bin behaves the same as
// under ./course test --sanitize. ASAN_OPTIONS, LSAN_OPTIONS and UBSAN_OPTIONS set in the
// environment still override each option named here.
//
// The sanitizer runtime calls these functions (weak in the runtime, strong here) before main.
// SF_LSAN_SUPPRESSIONS is the absolute path of tools/sanitizers/lsan.supp: the GL driver's own
// leaks, each suppression commented there.
//
// Mesa's DRI driver (llvmpipe's, loaded by eglInitialize) is kept loaded here until the process
// ends. eglTerminate unloads it otherwise, and the blocks its globals still point to then look
// leaked to LeakSanitizer, which runs at exit, with a stack in "<unknown module>" that no
// suppression can name. Kept, its globals are scanned like the program's and nothing is reported.
#include <dlfcn.h>

#include <cstdlib>
#include <string>

namespace {

// LeakSanitizer stops every thread at exit to scan their stacks and thread-local blocks.
// Sanitized programs rasterize on llvmpipe's calling thread, unless LP_NUM_THREADS is set (the
// same pictures: llvmpipe's threads split the work, not the maths), so that there are fewer
// threads to stop; that alone did not end the tracer's crash at exit (intercept_tls_get_addr,
// below, did).
__attribute__((constructor)) void quietTheGlDriver() {
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
  const char* given = std::getenv("LIBGL_DRIVERS_PATH");
  for (const std::string folder : {given ? given : "", "/usr/lib/x86_64-linux-gnu/dri", "/usr/lib64/dri", "/usr/lib/dri"}) {
    if (folder.empty()) continue;
    if (dlopen((folder + "/swrast_dri.so").c_str(), RTLD_LAZY | RTLD_LOCAL)) return;  // never closed
  }
}

}  // namespace

extern "C" {

// Leaks are looked for at exit (the default on Linux, said here so that it is seen); a static
// destroyed in the wrong order shows as a use after free, so destructors run as usual; an error
// ends the run with exit code 1 like a failed assertion.
// intercept_tls_get_addr=0: GCC 12's runtime (up to GCC 13 and LLVM 16) takes a dynamic TLS block
// whose start lies at a certain offset in its page for one with a pre-2.25 glibc header, reads
// the two words before it as an address and a length, and LeakSanitizer's tracer then faults on
// them at exit ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error", after a
// test that passed): which test depends on where malloc puts the block, not on llvmpipe's threads.
// Mesa's DRI driver and LLVM, loaded with dlopen, hold such blocks. Without the interceptor the
// tracer does not scan dynamic TLS blocks; leaks are still found, and none is reported here.
const char* __asan_default_options() {
  return "detect_leaks=1:strict_init_order=1:check_initialization_order=1:intercept_tls_get_addr=0";
}

const char* __lsan_default_options() { return "suppressions=" SF_LSAN_SUPPRESSIONS ":print_suppressions=0"; }

// Undefined behaviour stops the run with a stack (the build adds -fno-sanitize-recover).
const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

}
