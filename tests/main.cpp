// The test main: the built-in components and the test plugins (tests/plugins/) registered once,
// as a program linking hrisim does (agents/components.h), then every test.
#include <gtest/gtest.h>

#include "agents/components.h"
#include "plugins/plugins.h"

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  hrisim::RegisterBuiltIns();
  hrisim::test::RegisterTestPlugins();
  return RUN_ALL_TESTS();
}
