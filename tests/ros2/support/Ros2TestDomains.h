#pragma once

#include <cstdint>

namespace octotrav::test {

/// One DDS domain id per ros2. test that opens a participant (dds. and python. tests use
/// 110..189), so that ctest may run them in parallel.
enum Ros2TestDomain : uint32_t {
  kDomainCdrGolden = 190,
  kDomainRos2Grid = 191,
  kDomainRos2NoTransform = 192,
  kDomainRos2PoseTopic = 193,
  kDomainRos2RawService = 194,
  kDomainRos2Touched = 195,
};

}  // namespace octotrav::test
