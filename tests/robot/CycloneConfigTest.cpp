#include <dds/dds.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

// Domain ids of their own, so that these participants never meet those of other tests.
constexpr dds_domainid_t kDomain = 223;
constexpr dds_domainid_t kBrokenDomain = 224;

std::string loopbackConfig() {
  std::ifstream in(std::string(OCTOTRAV_TEST_CONFIG_DIR) + "/cyclonedds-loopback.xml");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(CycloneLoopbackConfig, IsAcceptedByCycloneDds) {
  const std::string xml = loopbackConfig();
  ASSERT_FALSE(xml.empty());
  const dds_entity_t domain = dds_create_domain(kDomain, xml.c_str());
  ASSERT_GT(domain, 0) << dds_strretcode(domain);
  const dds_entity_t participant = dds_create_participant(kDomain, nullptr, nullptr);
  EXPECT_GT(participant, 0) << dds_strretcode(participant);
  EXPECT_EQ(dds_delete(domain), DDS_RETCODE_OK);
}

TEST(CycloneLoopbackConfig, AMisspelledElementIsRefused) {
  // Shows that Cyclone checks the file at all: the same file with one element misspelt.
  std::string xml = loopbackConfig();
  const auto at = xml.find("<AllowMulticast>");
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, 16, "<AllowMultycast>");
  const auto end = xml.find("</AllowMulticast>");
  ASSERT_NE(end, std::string::npos);
  xml.replace(end, 17, "</AllowMultycast>");
  const dds_entity_t domain = dds_create_domain(kBrokenDomain, xml.c_str());
  EXPECT_LT(domain, 0);
  if (domain > 0) dds_delete(domain);
}

}  // namespace
