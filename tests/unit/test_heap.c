/* MpsHeapSetUp: an array of 256 KiB or more (at 80k particles the pressure
 * matrix's per-row arrays, 302 KB, allocated again at each new
 * preallocation) gets a mapping of its own, given back when freed, instead
 * of a place in the heap that stays resident. Run in a fresh process, before
 * anything else allocates: glibc maps only what the heap's free space
 * cannot serve. */
#include "mps_test.h"
#include "mps_log.h"
#include <stdlib.h>
#include <string.h>
#if defined(__GLIBC__)
  #include <malloc.h>
#endif

static void test_own_mapping(void **state)
{
  (void)state;
#if defined(__GLIBC__)
  const size_t     n = 300 * 1024;
  struct mallinfo2 before, during;
  char            *a;
  MpsHeapSetUp();
  before = mallinfo2();
  a      = malloc(n);
  assert_non_null(a);
  memset(a, 1, n);
  during = mallinfo2();
  assert_int_equal(during.hblks, before.hblks + 1);
  assert_true(during.hblkhd >= before.hblkhd + n);
  free(a);
  assert_int_equal(mallinfo2().hblks, before.hblks);
#else
  skip();
#endif
}

int main(void)
{
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_own_mapping)};
  return cmocka_run_group_tests(tests, NULL, NULL) ? 1 : 0;
}
