#pragma once

#include <cstdint>

namespace octotrav::test {

/// One DDS domain id per integration test, so that ctest may run them in parallel without
/// one test's server answering another's clients; the one table of them for every part:
/// dds. tests use 110..149, python. 150..189 (tests/python), ros2. 190..195, and
/// benchmarks.dds 196 (tests/benchmarks/dds_smoke.sh).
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
  kDomainRefreshEvery = 128,
  kDomainRefreshIdle = 129,
  kDomainRefreshSave = 130,
  kDomainRefreshShutdown = 131,
  kDomainRefreshZero = 132,
  kDomainFromRosDomainId = 133,
  kDomainOptionOverEnv = 134,
  kDomainOptionOverEnvDecoy = 135,
  kDomainLogLevels = 136,
  kDomainLogQuiet = 137,
  kDomainLogDebug = 138,
  kDomainEnvNotConsulted = 139,
  // ros2. tests
  kDomainCdrGolden = 190,
  kDomainRos2Grid = 191,
  kDomainRos2NoTransform = 192,
  kDomainRos2PoseTopic = 193,
  kDomainRos2RawService = 194,
  kDomainRos2Touched = 195,
};

}  // namespace octotrav::test
