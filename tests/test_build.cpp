// The test builds themselves: the sanitizer build must run every assert (no NDEBUG), or an
// assert in core would be checked by no test at all.
#include "test_support.h"

#include <cassert>

TEST_CASE("build: the sanitizer build compiles every assert in") {
#if defined(RLAB_SANITIZER_BUILD)
#if defined(NDEBUG)
  FAIL("NDEBUG is defined in the sanitizer build: no assert runs in CI");
#else
  bool evaluated = false;
  assert((evaluated = true));
  CHECK(evaluated);
#endif
#else
  rlab::test::skip("asserts are checked in the sanitizer build (build-asan/)");
#endif
}
