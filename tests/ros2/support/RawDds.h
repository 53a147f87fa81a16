#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <vector>

#include "octotrav_wire/DdsError.h"

struct ddsi_sertype;

namespace octotrav::test {

/// One topic of a test participant with a writer and a reader on it, to see the bytes Cyclone
/// DDS puts on the wire for a sample and to write bytes of our own as a sample.
class RawTopic {
 public:
  RawTopic(dds_entity_t participant, const dds_topic_descriptor_t* desc, const std::string& name);
  ~RawTopic();
  RawTopic(const RawTopic&) = delete;
  RawTopic& operator=(const RawTopic&) = delete;

  /// Writes the sample with dds_write and takes its serialized form from the reader.
  std::vector<uint8_t> serialize(const void* sample);
  /// Writes the bytes as they are (dds_writecdr). @return false when Cyclone refuses them
  bool writeRaw(const std::vector<uint8_t>& bytes);
  /// Takes one typed sample into `sample` (owned by the caller, freed with dds_sample_free).
  /// @return false when none arrived within timeout_s
  bool takeTyped(void* sample, double timeout_s = 5.0);

  dds_entity_t writer() const { return writer_.get(); }
  /// The topic's sertype, known after the first serialize().
  const ddsi_sertype* sertype() const { return type_; }
  dds_entity_t reader() const { return reader_.get(); }

 private:
  const dds_topic_descriptor_t* desc_;
  octotrav::dds::DdsEntity topic_, writer_, reader_;
  const ddsi_sertype* type_ = nullptr;  // from the first sample taken as CDR
};

/// Builds a serdata of the writer's type from bytes and writes it. @return dds_writecdr's code,
/// or DDS_RETCODE_BAD_PARAMETER when the bytes are not a valid sample of that type
dds_return_t writeCdr(dds_entity_t writer, const ddsi_sertype* type,
                      const std::vector<uint8_t>& bytes);

/// Takes one sample as CDR bytes from a reader within timeout_s. @return false when none came
bool takeCdr(dds_entity_t reader, std::vector<uint8_t>& bytes, double timeout_s,
             const ddsi_sertype** type = nullptr);

/// Bytes as "00 01 00 00 ..." for failure messages.
std::string hex(const std::vector<uint8_t>& b);

}  // namespace octotrav::test
