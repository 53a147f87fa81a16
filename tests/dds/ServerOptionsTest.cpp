// The command line of octotrav-server: every bad option or value is named in the message.
#include <gtest/gtest.h>

#include "server/ServerOptions.h"

namespace octotrav::server {
namespace {

TEST(ServerOptions, ParsesEveryOptionAndDefaultsSaveToTheMap) {
  auto o = ServerOptions::parse(
      {"--robot", "r.yaml", "--map", "m.ot", "--autosave", "2.5", "--domain", "42"});
  ASSERT_TRUE(o) << o.status().message();
  EXPECT_EQ(o->robot, "r.yaml");
  EXPECT_EQ(o->map, "m.ot");
  EXPECT_EQ(o->save_to, "m.ot");
  EXPECT_DOUBLE_EQ(o->autosave_s, 2.5);
  ASSERT_TRUE(o->domain.has_value());
  EXPECT_EQ(*o->domain, 42u);
  auto p = ServerOptions::parse({"--map", "m.ot", "--save-to", "s.ot"});
  ASSERT_TRUE(p);
  EXPECT_EQ(p->save_to, "s.ot");
  EXPECT_FALSE(p->domain.has_value());
}

TEST(ServerOptions, RefusesBadOptionsNamingThem) {
  auto expectRefused = [](std::vector<std::string> args, const std::string& needle) {
    auto o = ServerOptions::parse(args);
    ASSERT_FALSE(o) << needle;
    EXPECT_NE(o.status().message().find(needle), std::string::npos) << o.status().message();
  };
  expectRefused({"--bogus"}, "'--bogus'");
  expectRefused({"--map"}, "--map needs a value");
  expectRefused({"--autosave", "-1"}, "--autosave '-1'");
  expectRefused({"--autosave", "soon"}, "'soon'");
  expectRefused({"--domain", "233"}, "--domain '233'");
  expectRefused({"--domain", "7x"}, "'7x'");
}

}  // namespace
}  // namespace octotrav::server
