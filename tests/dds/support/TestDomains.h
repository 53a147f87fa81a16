#pragma once

#include <cstdint>

namespace octotrav::test {

/// One DDS domain id per integration test, so that ctest may run them in parallel without
/// one test's server answering another's clients. dds. tests use 110..149, python. 150..189.
enum TestDomain : uint32_t {
  kDomainScanQuery = 110,
  kDomainUpdates = 111,
  kDomainSaveLoad = 112,
  kDomainEveryRequest = 113,
  kDomainBadArguments = 114,
  kDomainBadInputs = 115,
  kDomainLargeReply = 116,
  kDomainTwoClients = 117,
  kDomainKillDuringAutosave = 118,
  kDomainVanishingClient = 119,
  kDomainFirstRequest = 120,
  kDomainRetriedMutation = 121,
  kDomainStatusTopic = 122,
  kDomainBoxPaging = 123,
  kDomainSignalSave = 124,
  kDomainBadMapAtStart = 125,
  kDomainExamplePlanner = 126,
  kDomainTactile = 127,
};

}  // namespace octotrav::test
