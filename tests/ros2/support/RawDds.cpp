#include "support/RawDds.h"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>

#include <chrono>
#include <cstdio>
#include <thread>

namespace octotrav::test {

using octotrav::dds::ddsCheck;
using octotrav::dds::DdsEntity;
using octotrav::dds::DdsQos;

RawTopic::RawTopic(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                   const std::string& name)
    : desc_(desc) {
  DdsQos qos;
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
  topic_ = DdsEntity(ddsCheck(dds_create_topic(participant, desc, name.c_str(), nullptr, nullptr),
                              "dds_create_topic", name));
  reader_ = DdsEntity(ddsCheck(dds_create_reader(participant, topic_.get(), qos.get(), nullptr),
                               "dds_create_reader", name));
  writer_ = DdsEntity(ddsCheck(dds_create_writer(participant, topic_.get(), qos.get(), nullptr),
                               "dds_create_writer", name));
}

RawTopic::~RawTopic() {
  if (type_ != nullptr) ddsi_sertype_unref(const_cast<ddsi_sertype*>(type_));
}

bool takeCdr(dds_entity_t reader, std::vector<uint8_t>& bytes, double timeout_s,
             const ddsi_sertype** type) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    const dds_return_t n = dds_takecdr(reader, &sd, 1, &info, DDS_ANY_STATE);
    if (n == 1 && info.valid_data) {
      const uint32_t size = ddsi_serdata_size(sd);
      bytes.assign(size, 0);
      ddsi_serdata_to_ser(sd, 0, size, bytes.data());
      if (type != nullptr) *type = ddsi_sertype_ref(sd->type);
      ddsi_serdata_unref(sd);
      return true;
    }
    if (n == 1) ddsi_serdata_unref(sd);
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::vector<uint8_t> RawTopic::serialize(const void* sample) {
  ddsCheck(dds_write(writer_.get(), sample), "dds_write");
  std::vector<uint8_t> bytes;
  const ddsi_sertype* type = nullptr;
  if (!takeCdr(reader_.get(), bytes, 5.0, &type)) return {};
  if (type_ == nullptr) {
    type_ = type;
  } else {
    ddsi_sertype_unref(const_cast<ddsi_sertype*>(type));
  }
  return bytes;
}

dds_return_t writeCdr(dds_entity_t writer, const ddsi_sertype* type,
                      const std::vector<uint8_t>& bytes) {
  ddsrt_iovec_t iov;
  iov.iov_base = const_cast<uint8_t*>(bytes.data());
  iov.iov_len = bytes.size();
  // from_ser_iov checks the bytes against the type (Cyclone's normalize step): invalid
  // bytes give no serdata.
  ddsi_serdata* sd = ddsi_serdata_from_ser_iov(type, SDK_DATA, 1, &iov, bytes.size());
  if (sd == nullptr) return DDS_RETCODE_BAD_PARAMETER;
  return dds_writecdr(writer, sd);  // takes the reference
}

bool RawTopic::writeRaw(const std::vector<uint8_t>& bytes) {
  if (type_ == nullptr) return false;  // serialize() first: it learns the topic's sertype
  return writeCdr(writer_.get(), type_, bytes) == DDS_RETCODE_OK;
}

bool RawTopic::takeTyped(void* sample, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    void* samples[1] = {sample};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader_.get(), samples, &info, 1, 1);
    if (n == 1 && info.valid_data) return true;
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string hex(const std::vector<uint8_t>& b) {
  std::string s;
  char buf[4];
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02x", b[i]);
    if (i > 0) s += (i % 16 == 0) ? "\n" : " ";
    s += buf;
  }
  return s;
}

}  // namespace octotrav::test
