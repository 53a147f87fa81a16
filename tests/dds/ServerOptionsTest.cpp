// The command line of octotrav-server: every bad option or value is named in the message.
#include <gtest/gtest.h>

#include <optional>
#include <utility>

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

TEST(ServerOptions, RefreshEveryScanAndAfterIdleInputByDefault) {
  auto d = ServerOptions::parse({});
  ASSERT_TRUE(d) << d.status().message();
  EXPECT_EQ(d->refresh_every, 1u);
  EXPECT_EQ(d->refresh_idle_ms, 200u);
  auto o = ServerOptions::parse({"--refresh-every", "5", "--refresh-idle-ms", "0"});
  ASSERT_TRUE(o) << o.status().message();
  EXPECT_EQ(o->refresh_every, 5u);
  EXPECT_EQ(o->refresh_idle_ms, 0u);
  auto m = ServerOptions::parse({"--refresh-every", "1000000", "--refresh-idle-ms", "600000"});
  ASSERT_TRUE(m) << m.status().message();
  EXPECT_EQ(m->refresh_every, 1000000u);
  EXPECT_EQ(m->refresh_idle_ms, 600000u);
}

TEST(ServerOptions, ThreadsAutoByDefaultOrOneToSixtyFour) {
  auto d = ServerOptions::parse({});
  ASSERT_TRUE(d) << d.status().message();
  EXPECT_EQ(d->threads, 0u);  // auto
  auto chosen = ServerOptions::parse({"--threads", "3"});
  ASSERT_TRUE(chosen) << chosen.status().message();
  auto back = ServerOptions::parse({"--threads", "3", "--threads", "auto"});
  ASSERT_TRUE(back) << back.status().message();
  EXPECT_EQ(back->threads, 0u);
  auto one = ServerOptions::parse({"--threads", "1"});
  ASSERT_TRUE(one) << one.status().message();
  EXPECT_EQ(one->threads, 1u);
  auto most = ServerOptions::parse({"--threads", "64"});
  ASSERT_TRUE(most) << most.status().message();
  EXPECT_EQ(most->threads, 64u);
  for (const char* bad : {"0", "65", "-1", "two", "1.5", "", "Auto"}) {
    auto o = ServerOptions::parse({"--threads", bad});
    ASSERT_FALSE(o) << bad;
    EXPECT_NE(o.status().message().find("--threads"), std::string::npos) << o.status().message();
  }
}

TEST(ServerOptions, PredictionMemoOnByDefaultOnOrOff) {
  auto d = ServerOptions::parse({});
  ASSERT_TRUE(d) << d.status().message();
  EXPECT_TRUE(d->prediction_memo);
  auto off = ServerOptions::parse({"--prediction-memo", "off"});
  ASSERT_TRUE(off) << off.status().message();
  EXPECT_FALSE(off->prediction_memo);
  auto on = ServerOptions::parse({"--prediction-memo", "off", "--prediction-memo", "on"});
  ASSERT_TRUE(on) << on.status().message();
  EXPECT_TRUE(on->prediction_memo);
  for (const char* bad : {"", "yes", "0", "OFF"}) {
    auto o = ServerOptions::parse({"--prediction-memo", bad});
    ASSERT_FALSE(o) << bad;
    EXPECT_NE(o.status().message().find("--prediction-memo"), std::string::npos)
        << o.status().message();
  }
  EXPECT_FALSE(ServerOptions::parse({"--prediction-memo"}));  // no value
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
  expectRefused({"--domain", "+5"}, "--domain '+5' is not a domain id 0..232");
  expectRefused({"--domain", " 5"}, "--domain ' 5'");
  expectRefused({"--domain", "-0"}, "--domain '-0'");
  expectRefused({"--domain", ""}, "--domain ''");
  // A server has nobody to ask for a refresh: 0 would leave the scores stale for good.
  expectRefused({"--refresh-every", "0"}, "--refresh-every 0");
  expectRefused({"--refresh-every", "-1"}, "--refresh-every '-1'");
  expectRefused({"--refresh-every", "2.5"}, "--refresh-every '2.5'");
  expectRefused({"--refresh-every", "often"}, "--refresh-every 'often'");
  expectRefused({"--refresh-every", ""}, "--refresh-every ''");
  expectRefused({"--refresh-every", "1000001"}, "--refresh-every '1000001'");
  expectRefused({"--refresh-every"}, "--refresh-every needs a value");
  expectRefused({"--refresh-idle-ms", "-5"}, "--refresh-idle-ms '-5'");
  expectRefused({"--refresh-idle-ms", "0.5"}, "--refresh-idle-ms '0.5'");
  expectRefused({"--refresh-idle-ms", "600001"}, "--refresh-idle-ms '600001'");
  expectRefused({"--refresh-idle-ms", "99999999999"}, "--refresh-idle-ms '99999999999'");
  expectRefused({"--refresh-idle-ms"}, "--refresh-idle-ms needs a value");
}

TEST(ServerOptions, ValuesAfterAnEqualsSignAsAfterASpace) {
  auto o = ServerOptions::parse({"--domain=5", "--map=m.ot", "--autosave=2", "--threads=auto",
                                 "--refresh-every=3", "--log-level=debug"});
  ASSERT_TRUE(o) << o.status().message();
  EXPECT_EQ(o->domain, std::optional<uint32_t>(5u));
  EXPECT_EQ(o->map, "m.ot");
  EXPECT_DOUBLE_EQ(o->autosave_s, 2.0);
  EXPECT_EQ(o->refresh_every, 3u);
  EXPECT_EQ(o->log_level, LogLevel::kDebug);
  // A value that starts with '-' still is the option's value, and still refused by its check.
  auto negative = ServerOptions::parse({"--autosave=-1"});
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.status().message().find("--autosave '-1'"), std::string::npos);
}

TEST(ServerOptions, LogLevelInfoByDefaultOrNamed) {
  auto d = ServerOptions::parse({});
  ASSERT_TRUE(d);
  EXPECT_EQ(d->log_level, LogLevel::kInfo);
  for (const auto& [name, level] :
       {std::pair{"error", LogLevel::kError}, std::pair{"warn", LogLevel::kWarn},
        std::pair{"debug", LogLevel::kDebug}}) {
    auto o = ServerOptions::parse({"--log-level", name});
    ASSERT_TRUE(o) << name;
    EXPECT_EQ(o->log_level, level);
  }
  auto bad = ServerOptions::parse({"--log-level", "loud"});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.status().message().find("--log-level 'loud' is not error, warn, info or debug"),
            std::string::npos)
      << bad.status().message();
}

TEST(ServerOptions, HelpAndVersionStopBeforeTheValuesAreChecked) {
  auto help = ServerOptions::parse({"--threads", "many", "--help"});
  ASSERT_TRUE(help) << help.status().message();
  EXPECT_TRUE(help->help);
  auto version = ServerOptions::parse({"--version"});
  ASSERT_TRUE(version);
  EXPECT_TRUE(version->version);
  EXPECT_FALSE(version->help);
}

TEST(ServerOptions, HelpNamesEveryOption) {
  const std::string help = ServerOptions::usage();
  EXPECT_EQ(help.rfind("usage: octotrav-server", 0), 0u) << help;
  for (const char* opt : {"--robot CONFIG",
                          "--map MAP.ot",
                          "--save-to MAP.ot",
                          "--autosave SECONDS",
                          "--domain N",
                          "--refresh-every N",
                          "--refresh-idle-ms MS",
                          "--threads N|auto",
                          "--prediction-memo on|off",
                          "--log-level LEVEL",
                          "--cloud-topic NAME",
                          "--map-frame NAME",
                          "--pose-topic NAME",
                          "--pose-frame NAME",
                          "--tf-wait SECONDS",
                          "--floors NAME:HEIGHT[,...]",
                          "--grid-rate HZ",
                          "--marker-rate HZ",
                          "--version",
                          "--help",
                          "ROS_DOMAIN_ID"}) {
    EXPECT_NE(help.find(opt), std::string::npos) << opt << " in\n" << help;
  }
}

TEST(ServerOptions, PositionalArgumentsAreRefused) {
  auto o = ServerOptions::parse({"map.ot"});
  ASSERT_FALSE(o);
  EXPECT_NE(o.status().message().find("unexpected argument 'map.ot'"), std::string::npos)
      << o.status().message();
}

}  // namespace
}  // namespace octotrav::server
