// libFuzzer harness: the fingerprint reader (splintr::DecodeFingerprint) on arbitrary bytes.
// A valid CRC is the first thing the reader checks, so the harness also fixes the checksum
// of the input (its last four bytes) half of the time: the ridge decoders behind it get fuzzed
// too. Only common::InputError may leave the reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.h"
#include "splintr/bytes.h"
#include "splintr/compare.h"
#include "splintr/config.h"
#include "splintr/fingerprint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const splintr::Config config = splintr::Config::Defaults();
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size >= 4 && (size & 1)) {
    splintr::ByteWriter crc;
    crc.U32(splintr::Crc32(std::string_view(bytes).substr(0, size - 4)));
    bytes.replace(size - 4, 4, crc.bytes());
  }
  try {
    const splintr::Fingerprint fp = splintr::DecodeFingerprint(config, bytes, "<fuzz>");
    (void)splintr::EncodeFingerprint(fp);
    (void)splintr::Compare(config, fp, fp);
  } catch (const common::InputError&) {
  }
  return 0;
}
