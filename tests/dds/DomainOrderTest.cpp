// The domain order of the server and the clients: --domain, then ROS_DOMAIN_ID, then the
// Cyclone DDS configuration, then 0.
#include <gtest/gtest.h>

#include "command_line/DomainOrder.h"

namespace octotrav::command_line {
namespace {

TEST(DomainOrder, TheOptionWinsOverTheEnvironment) {
  auto c = chooseDomain(7u, "9");
  ASSERT_TRUE(c) << c.status().message();
  EXPECT_EQ(c->id, std::optional<uint32_t>(7u));
  EXPECT_EQ(c->source, "--domain");
  // The environment is not even read then: a bad value does not matter.
  EXPECT_TRUE(chooseDomain(7u, "nonsense"));
}

TEST(DomainOrder, ThenRosDomainIdThenTheConfiguration) {
  auto env = chooseDomain(std::nullopt, "42");
  ASSERT_TRUE(env) << env.status().message();
  EXPECT_EQ(env->id, std::optional<uint32_t>(42u));
  EXPECT_EQ(env->source, "ROS_DOMAIN_ID");
  for (const char* unset : {static_cast<const char*>(nullptr), ""}) {
    auto config = chooseDomain(std::nullopt, unset);
    ASSERT_TRUE(config);
    EXPECT_FALSE(config->id.has_value()) << "Cyclone's default: the configuration's, else 0";
    EXPECT_EQ(config->source, "configuration");
  }
}

TEST(DomainOrder, ABadRosDomainIdIsRefusedNamingIt) {
  for (const char* bad : {"x", "233", "-1", " 5", "5 ", "+5", "1e2", "0x10"}) {
    auto c = chooseDomain(std::nullopt, bad);
    ASSERT_FALSE(c) << bad;
    EXPECT_NE(c.status().message().find("ROS_DOMAIN_ID '" + std::string(bad) + "'"),
              std::string::npos)
        << c.status().message();
  }
}

TEST(DomainOrder, DomainIdsAreDigitsUpTo232) {
  EXPECT_EQ(parseDomainId("0"), std::optional<uint32_t>(0u));
  EXPECT_EQ(parseDomainId("232"), std::optional<uint32_t>(232u));
  EXPECT_EQ(parseDomainId("007"), std::optional<uint32_t>(7u));
  for (const char* bad : {"", "233", "1000", "-0", "a", "12345678901234567890"}) {
    EXPECT_FALSE(parseDomainId(bad)) << bad;
  }
}

}  // namespace
}  // namespace octotrav::command_line
