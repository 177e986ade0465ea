// GoogleTest main: Kokkos is initialised only when tests actually run, after GoogleTest has
// consumed its flags, so `--gtest_list_tests` (used by gtest_discover_tests) prints nothing else.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  Kokkos::ScopeGuard guard(argc, argv);
  return RUN_ALL_TESTS();
}
